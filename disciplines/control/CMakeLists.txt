add_library(tandem_control linear_system.cpp margins.cpp loops.cpp analysis.cpp tuning.cpp settings.cpp design.cpp control_component.cpp)
target_link_libraries(tandem_control PUBLIC tandem_core tandem_dynamics Eigen3::Eigen NLopt::nlopt)
tandem_add_test(cruise_control
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_cruise_control.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_cruise_control_wigeon.cpp
  LIBS tandem_control)
