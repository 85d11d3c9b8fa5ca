add_library(tandem_mass mass_properties.cpp mass_component.cpp)
target_link_libraries(tandem_mass PUBLIC tandem_core)
tandem_add_test(mass SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_mass.cpp LIBS tandem_mass)
