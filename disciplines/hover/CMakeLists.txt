add_library(tandem_hover acai.cpp hover_model.cpp facet_cache.cpp rotor_layout.cpp hover_component.cpp)
target_link_libraries(tandem_hover PUBLIC tandem_core Eigen3::Eigen)
# The facet loops take square roots of sums of squares, never of a negative number: without
# errno for std::sqrt they run in vector registers (the results are the same bits).
target_compile_options(tandem_hover PRIVATE -fno-math-errno)
tandem_add_test(hover
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover_component.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover_cli.cpp
  LIBS tandem_hover)
tandem_add_benchmark(hover SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_hover.cpp LIBS tandem_hover)
tandem_add_test(hover_facets
  SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover_facets.cpp
          ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover_bounds.cpp
  LIBS tandem_hover)
# CI smoke run: every hover benchmark executes (a few iterations each; no timing is checked).
if(TARGET bench_hover)
  add_test(NAME "bench_hover executes" COMMAND bench_hover --benchmark_min_time=0.001)
endif()
