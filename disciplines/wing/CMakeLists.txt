add_library(tandem_wing flight_condition.cpp flight_condition_component.cpp wing_placement.cpp
  wing_placement_component.cpp wing_mass_law.cpp)
target_link_libraries(tandem_wing PUBLIC tandem_core tandem_aero tandem_weights)
tandem_add_test(wing_placement SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_wing_placement.cpp
  LIBS tandem_wing)
