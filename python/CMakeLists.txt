# The Python module `tandem` (issue 18, docs/python.md): pybind11 bindings of the engine's one
# evaluation path (core's Problem, converge and result_json) and of the CLI's commands, which are
# compiled in from app/ (every source of the `tandem` executable but main.cpp), so that
# tandem.optimize, tandem.sweep, tandem.evaluate and tandem.describe run the very code of
# `tandem optimize`, `sweep`, `eval` and `list`.
#
# The package is laid out in <build>/python/tandem (PYTHONPATH=<build>/python), and
# `cmake --install` puts it in TANDEM_PYTHON_INSTALL_DIR under the prefix.
get_target_property(cli_sources tandem SOURCES)
get_target_property(cli_libraries tandem LINK_LIBRARIES)
get_target_property(cli_definitions tandem COMPILE_DEFINITIONS)
# The module runs studies on threads; `mpirun tandem sweep` is the executable's (issue 17): its MPI
# library and switch are left out here, so that a sweep_command built with TANDEM_MPI=0 runs the
# threaded study (and refuses a launch by mpirun with more than one process).
list(FILTER cli_libraries EXCLUDE REGEX "(_mpi$|^MPI::)")
if(cli_definitions)
  list(FILTER cli_definitions EXCLUDE REGEX "^TANDEM_MPI=")
endif()
list(APPEND cli_definitions TANDEM_MPI=0)
set(app_sources)
foreach(source ${cli_sources})
  if(NOT source MATCHES "(^|/)main\\.cpp$")
    if(IS_ABSOLUTE "${source}")
      list(APPEND app_sources "${source}")
    else()
      list(APPEND app_sources "${PROJECT_SOURCE_DIR}/app/${source}")
    endif()
  endif()
endforeach()

pybind11_add_module(tandem_python MODULE NO_EXTRAS
  src/module.cpp src/engine.cpp src/results.cpp src/commands.cpp ${app_sources})
set_target_properties(tandem_python PROPERTIES
  OUTPUT_NAME _tandem
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/tandem)
target_include_directories(tandem_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tandem_python PRIVATE ${cli_libraries} Threads::Threads)
target_compile_definitions(tandem_python PRIVATE ${cli_definitions})

# The pure-Python part of the package, copied next to the extension at every build.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tandem/*.py)
set(package_copies)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  set(copy ${CMAKE_BINARY_DIR}/python/tandem/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${copy}
                     DEPENDS ${file} COMMENT "tandem package: ${name}")
  list(APPEND package_copies ${copy})
endforeach()
add_custom_target(tandem_python_package ALL DEPENDS ${package_copies})
add_dependencies(tandem_python tandem_python_package)

# Install: the platform's site directory under the prefix (Debian: lib/python3.X/dist-packages,
# which /usr/local's python3 reads; elsewhere lib/python3.X/site-packages).
if(NOT DEFINED TANDEM_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sys, sysconfig; v = '%d.%d' % sys.version_info[:2]; d = 'dist-packages' if sysconfig.get_default_scheme() == 'posix_local' else 'site-packages'; print('lib/python' + v + '/' + d)"
    OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TANDEM_PYTHON_INSTALL_DIR ${python_site} CACHE STRING
      "where cmake --install puts the tandem package, relative to CMAKE_INSTALL_PREFIX")
endif()
install(TARGETS tandem_python LIBRARY DESTINATION ${TANDEM_PYTHON_INSTALL_DIR}/tandem)
install(FILES ${package_files} DESTINATION ${TANDEM_PYTHON_INSTALL_DIR}/tandem)

# The pytest suite (tests/python), one CTest test per file so that ctest -j runs them side by
# side; TANDEM_BIN is the CLI the results are compared with.
if(TANDEM_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
  foreach(test_file ${python_tests})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME "python ${test_name}"
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties("python ${test_name}" PROPERTIES
      TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TANDEM_BIN=$<TARGET_FILE:tandem>;TANDEM_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
