# Design-space sweeps (issue 10): study reading, grid / Latin hypercube / Sobol samples, the
# parallel runner and its SQLite recorder.
find_package(SQLite3 REQUIRED)
# The designs of experiments on their own: the sweep and the optimiser's multi-start use them.
add_library(tandem_sampling sampling.cpp)
target_include_directories(tandem_sampling PUBLIC ${PROJECT_SOURCE_DIR})
add_library(tandem_sweep
  database_lock.cpp distributions.cpp recorder.cpp recorder_read.cpp refinement.cpp runner.cpp
  sqlite_statement.cpp statistics.cpp statistics_report.cpp study.cpp study_cases.cpp
  study_hash.cpp study_names.cpp study_optimization.cpp uncertainty_analysis.cpp)
target_link_libraries(tandem_sweep PUBLIC tandem_core tandem_sampling tandem_optimizers
  PRIVATE SQLite::SQLite3 Threads::Threads)

# The tests run the real `tandem sweep` (app/), including the interruption tests.
tandem_add_test(sweep SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep_recorder.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep_outputs.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep_plots.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep_base_config.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_sweep_optimize.cpp
                LIBS tandem_sweep tandem_disciplines SQLite::SQLite3 Threads::Threads)
if(TARGET test_sweep)
  add_dependencies(test_sweep tandem)
  target_compile_definitions(test_sweep PRIVATE TANDEM_EXECUTABLE="$<TARGET_FILE:tandem>")
endif()
tandem_add_benchmark(sweep SOURCES ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_sweep.cpp
                     LIBS tandem_sweep tandem_disciplines)
# CI smoke run: every sweep benchmark executes (one pass each; no timing is checked).
if(TARGET bench_sweep)
  add_test(NAME "bench_sweep executes" COMMAND bench_sweep --benchmark_min_time=0.001)
endif()

# Uncertainty studies (issue 24): distributions, statistics, Sobol indices; the bad-input and
# Wigeon checks run the real `tandem sweep`.
tandem_add_test(uncertainty SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_uncertainty.cpp
                ${PROJECT_SOURCE_DIR}/tests/optimizers/test_uncertainty_cli.cpp
                LIBS tandem_sweep tandem_disciplines SQLite::SQLite3)
if(TARGET test_uncertainty)
  add_dependencies(test_uncertainty tandem)
  target_compile_definitions(test_uncertainty PRIVATE TANDEM_EXECUTABLE="$<TARGET_FILE:tandem>")
endif()

# Refinement of a grid near its requirements' boundaries (issue 25); runs the real `tandem sweep`.
tandem_add_test(refinement SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_refinement.cpp
                LIBS tandem_sweep tandem_disciplines SQLite::SQLite3)
if(TARGET test_refinement)
  add_dependencies(test_refinement tandem)
endif()
