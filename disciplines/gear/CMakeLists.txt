add_library(tandem_gear gear_placement.cpp gear_component.cpp gear_config_checks.cpp
  gear_constraints.cpp)
target_link_libraries(tandem_gear PUBLIC tandem_core)
tandem_add_test(landing_gear
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_landing_gear.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_landing_gear_component.cpp
  LIBS tandem_gear)
