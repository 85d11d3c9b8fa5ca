# Drivers of a converged model: the Optimizer interface, its NLopt and Ipopt backends (the only
# files that include those libraries), the "optimization" config section and the result writer.
add_library(tandem_optimizers
  optimizer.cpp evaluator.cpp spec_checks.cpp config_reader.cpp noise_tolerances.cpp report.cpp
  nlopt_optimizer.cpp ipopt_optimizer.cpp)
target_link_libraries(tandem_optimizers PUBLIC tandem_core PRIVATE NLopt::nlopt PkgConfig::IPOPT)
tandem_add_test(optimizers
  SOURCES ${PROJECT_SOURCE_DIR}/tests/optimizers/test_optimizers.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_optimizers_config.cpp
          ${PROJECT_SOURCE_DIR}/tests/optimizers/test_noise_tolerances.cpp
  LIBS tandem_optimizers)
add_subdirectory(sweep)
