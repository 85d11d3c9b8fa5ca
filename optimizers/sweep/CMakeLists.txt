# Design-space sweeps (issue 10): study reading, grid / Latin hypercube / Sobol samples, the
# parallel runner and its SQLite recorder.
find_package(SQLite3 REQUIRED)
add_library(tandem_sweep study.cpp sampling.cpp recorder.cpp runner.cpp)
target_link_libraries(tandem_sweep PUBLIC tandem_core PRIVATE SQLite::SQLite3 Threads::Threads)

# `tandem sweep` on its own, so that the interruption tests run the real command without
# app/main.cpp.
add_executable(tandem_sweep_driver ${PROJECT_SOURCE_DIR}/app/sweep_command.cpp
                                   ${PROJECT_SOURCE_DIR}/tests/optimizers/sweep_driver.cpp)
target_link_libraries(tandem_sweep_driver PRIVATE tandem_sweep tandem_disciplines CLI11::CLI11)

tandem_add_test(sweep SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep.cpp
                LIBS tandem_sweep tandem_disciplines SQLite::SQLite3 Threads::Threads)
if(TARGET test_sweep)
  add_dependencies(test_sweep tandem_sweep_driver)
  target_compile_definitions(test_sweep PRIVATE
                             SWEEP_DRIVER="$<TARGET_FILE:tandem_sweep_driver>")
endif()
tandem_add_benchmark(sweep SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_sweep.cpp
                     LIBS tandem_sweep tandem_disciplines)
