tandem_add_test(fixed_point SOURCES core/test_fixed_point.cpp core/test_anderson.cpp LIBS tandem_core)
tandem_add_test(config SOURCES core/test_config.cpp core/test_config_extends.cpp LIBS tandem_core)
tandem_add_test(summary SOURCES core/test_summary.cpp LIBS tandem_core)
tandem_add_test(cli SOURCES app/test_cli.cpp LIBS tandem_core)
tandem_add_test(wigeon_convergence SOURCES integration/test_wigeon_convergence.cpp LIBS tandem_disciplines)
tandem_add_test(coupling SOURCES integration/test_coupling.cpp LIBS tandem_disciplines)
tandem_add_test(vahana SOURCES integration/test_vahana.cpp LIBS tandem_disciplines)
tandem_add_test(vahana_lhs SOURCES integration/test_vahana_lhs.cpp LIBS tandem_core sqlite3)
tandem_add_test(wigeon_optimize SOURCES integration/test_wigeon_optimize.cpp LIBS tandem_core)
tandem_add_test(design_space_map SOURCES integration/test_design_space_map.cpp LIBS tandem_core)
tandem_add_test(config_docs SOURCES integration/test_config_docs.cpp LIBS tandem_disciplines
                tandem_optimizers)
tandem_add_test(defaults_review SOURCES integration/test_defaults_review.cpp
                LIBS tandem_disciplines)
tandem_add_benchmark(converge SOURCES benchmarks/bench_converge.cpp LIBS tandem_disciplines)
# CI smoke run: every convergence benchmark executes (a few iterations each; no timing is checked).
if(TARGET bench_converge)
  add_test(NAME "bench_converge executes" COMMAND bench_converge --benchmark_min_time=0.001)
endif()
# The example discipline of docs/adding_a_discipline.md (a fixture, not shipped).
add_subdirectory(example_discipline)
# `mpirun tandem sweep` (issue 17): only in a build with MPI.
add_subdirectory(mpi)
