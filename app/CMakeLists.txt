add_executable(tandem main.cpp commands.cpp converge_assembly.cpp json_file.cpp
  optimize_command.cpp optimum_check.cpp sweep_command.cpp)
target_link_libraries(tandem PRIVATE tandem_disciplines tandem_optimizers tandem_sweep CLI11::CLI11 spdlog::spdlog)
