add_library(tandem_hover acai.cpp hover_model.cpp hover_component.cpp)
target_link_libraries(tandem_hover PUBLIC tandem_core Eigen3::Eigen)
tandem_add_test(hover SOURCES ${PROJECT_SOURCE_DIR}/tests/disciplines/test_hover.cpp LIBS tandem_hover)
tandem_add_benchmark(hover SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_hover.cpp LIBS tandem_hover)
