add_library(tandem_mass mass_properties.cpp mass_items.cpp mass_component.cpp cg_excursion_component.cpp)
target_link_libraries(tandem_mass PUBLIC tandem_core)
tandem_add_test(mass SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_mass.cpp LIBS tandem_mass)
tandem_add_test(cg_excursion SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_cg_excursion.cpp LIBS tandem_mass)
