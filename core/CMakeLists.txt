add_library(tandem_core
  anderson.cpp bounds.cpp component.cpp config.cpp config_checks.cpp config_compose.cpp config_node.cpp config_text.cpp
  constraint.cpp errors.cpp fixed_point.cpp input_file.cpp model.cpp output_file.cpp parameters.cpp
  problem.cpp registry.cpp result.cpp strict_json.cpp summary.cpp text.cpp)
target_include_directories(tandem_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tandem_core PUBLIC nlohmann_json::nlohmann_json)
