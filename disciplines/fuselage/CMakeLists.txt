add_library(tandem_fuselage fuselage_component.cpp)
target_link_libraries(tandem_fuselage PUBLIC tandem_core tandem_weights)
tandem_add_test(fuselage SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_fuselage.cpp
  LIBS tandem_fuselage)
