add_library(tandem_weights wing_mass.cpp tail_mass.cpp fuselage_mass.cpp)
target_include_directories(tandem_weights PUBLIC ${PROJECT_SOURCE_DIR})
tandem_add_test(weights SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_weights.cpp
  LIBS tandem_weights)
