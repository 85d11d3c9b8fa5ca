# Drivers of a converged model: the Optimizer interface, its NLopt and Ipopt backends (the only
# files that include those libraries), the "optimization" config section, post-optimality,
# multi-start and the result writer.
add_library(tandem_optimizers
  optimizer.cpp evaluator.cpp spec_checks.cpp config_reader.cpp noise_tolerances.cpp
  post_optimality.cpp multi_start.cpp multi_start_report.cpp report.cpp nlopt_optimizer.cpp ipopt_optimizer.cpp)
target_link_libraries(tandem_optimizers PUBLIC tandem_core
  PRIVATE tandem_sampling Eigen3::Eigen NLopt::nlopt PkgConfig::IPOPT)
tandem_add_test(optimizers
  SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_optimizers.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_optimizers_config.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_noise_tolerances.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_post_optimality.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_multi_start.cpp
  LIBS tandem_optimizers)
add_subdirectory(sweep)

# `mpirun -n N tandem sweep` (issue 17, docs/cluster.md): rank 0 hands out cases and records, the
# other ranks evaluate. Only with TANDEM_WITH_MPI (top-level TANDEM_MPI: on when MPI is found).
if(TANDEM_WITH_MPI)
  add_library(tandem_sweep_mpi sweep/mpi_runner.cpp sweep/mpi_wire.cpp)
  target_link_libraries(tandem_sweep_mpi PUBLIC tandem_sweep PRIVATE MPI::MPI_CXX Threads::Threads)
endif()
