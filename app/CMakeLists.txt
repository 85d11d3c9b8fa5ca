add_executable(tandem main.cpp commands.cpp converge_assembly.cpp json_file.cpp
  optimize_command.cpp optimum_check.cpp sweep_command.cpp)
target_link_libraries(tandem PRIVATE tandem_disciplines tandem_optimizers tandem_sweep CLI11::CLI11 spdlog::spdlog)
# `mpirun -n N tandem sweep` (issue 17): without MPI (TANDEM_MPI=OFF, or none found) tandem has
# every other feature, and a sweep started by mpirun with more than one process is refused.
if(TANDEM_WITH_MPI)
  target_link_libraries(tandem PRIVATE tandem_sweep_mpi)
  target_compile_definitions(tandem PRIVATE TANDEM_MPI=1)
else()
  target_compile_definitions(tandem PRIVATE TANDEM_MPI=0)
endif()
