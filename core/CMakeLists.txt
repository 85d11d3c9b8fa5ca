add_library(tandem_core
  bounds.cpp component.cpp config.cpp constraint.cpp errors.cpp fixed_point.cpp model.cpp
  output_file.cpp parameters.cpp problem.cpp registry.cpp result.cpp text.cpp)
target_include_directories(tandem_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tandem_core PUBLIC nlohmann_json::nlohmann_json)
