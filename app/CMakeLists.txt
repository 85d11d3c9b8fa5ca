add_executable(tandem main.cpp commands.cpp)
target_link_libraries(tandem PRIVATE tandem_disciplines CLI11::CLI11 spdlog::spdlog)
