add_library(tandem_derivatives stability_derivatives.cpp stability_axes.cpp lateral_criteria.cpp
  derivatives_component.cpp)
target_link_libraries(tandem_derivatives PUBLIC tandem_dynamics tandem_aero tandem_tail)
tandem_add_test(derivatives SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_derivatives.cpp LIBS tandem_derivatives)
