# `mpirun tandem sweep` (issue 17, docs/cluster.md): the message format, and the real command under
# mpirun (mpi_sweep_test.py): equality with the threaded run, resume after SIGINT and after SIGKILL
# of a worker, one case, nothing left, refusals. Release build only (scripts/test.sh configures the
# sanitizer build with TANDEM_MPI=OFF). CI runs as root: Open MPI's allow-run-as-root variables are
# set for these tests only. Each scenario is bounded by TIMEOUT here and by timeout(1) on every
# command inside; RESOURCE_LOCK keeps two MPI jobs from sharing the 2-core machine at once.
if(NOT TANDEM_WITH_MPI OR NOT TANDEM_TESTS)
  return()
endif()

tandem_add_test(mpi_wire SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi_wire.cpp
                LIBS tandem_sweep_mpi)
target_include_directories(test_mpi_wire PRIVATE ${PROJECT_SOURCE_DIR})

find_program(TANDEM_PYTHON3 NAMES python3 REQUIRED)
set(tandem_mpirun "${MPIEXEC_EXECUTABLE}")
if(NOT tandem_mpirun)
  set(tandem_mpirun mpirun)
endif()
# `reference` makes the uninterrupted threaded run that the four interruption scenarios compare
# with, once (a fixture; each scenario makes it itself when run alone).
set(tandem_mpi_shared ${CMAKE_CURRENT_BINARY_DIR}/shared)
foreach(scenario reference equal_map equal_lhs one_case sigint_resume sigkill_worker sigterm_worker
                 silent_worker refusals equal_refine equal_uncertainty)
  add_test(NAME "mpi sweep ${scenario}"
           COMMAND ${TANDEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_test.py
                   --tandem $<TARGET_FILE:tandem> --mpirun ${tandem_mpirun}
                   --shared ${tandem_mpi_shared} ${scenario}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("mpi sweep ${scenario}" PROPERTIES
    TIMEOUT 240
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    RESOURCE_LOCK tandem_mpi
    LABELS mpi)
endforeach()
set_tests_properties("mpi sweep reference" PROPERTIES FIXTURES_SETUP tandem_mpi_reference)
foreach(scenario sigint_resume sigkill_worker sigterm_worker silent_worker)
  set_tests_properties("mpi sweep ${scenario}" PROPERTIES FIXTURES_REQUIRED tandem_mpi_reference)
endforeach()
