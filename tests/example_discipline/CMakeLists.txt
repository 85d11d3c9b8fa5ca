# The example discipline of docs/adding_a_discipline.md, built and tested as a test fixture only:
# it is not in disciplines/all.cpp, so the shipped engine does not have it.
add_library(tandem_example_discipline STATIC wing_loading_component.cpp)
target_link_libraries(tandem_example_discipline PUBLIC tandem_core)
tandem_add_test(example_discipline SOURCES test_example_discipline.cpp
  LIBS tandem_example_discipline tandem_disciplines)
