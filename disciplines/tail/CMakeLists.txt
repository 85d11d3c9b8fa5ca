add_library(tandem_tail effectiveness.cpp vertical_tail.cpp elevon.cpp aileron.cpp
  vertical_tail_component.cpp elevon_component.cpp aileron_component.cpp)
target_link_libraries(tandem_tail PUBLIC tandem_core tandem_aero tandem_weights)
tandem_add_test(vertical_tail
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_vertical_tail.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_vertical_tail_tip_fins.cpp
  LIBS tandem_tail)
tandem_add_test(control_surfaces
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_control_surfaces.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_aileron.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_aileron_shared.cpp
  LIBS tandem_tail)
