cmake_minimum_required(VERSION 3.25)
project(tandem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TANDEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TANDEM_TESTS "Build the Catch2 test suite" ON)
option(TANDEM_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TANDEM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# `mpirun -n N tandem sweep` (issue 17, docs/cluster.md): AUTO (the default) builds it when CMake's
# FindMPI finds MPI (Open MPI: libopenmpi-dev), found afresh at every configure; ON requires MPI;
# OFF leaves it out, and every other feature is built. Only MPI's C API is called: the deprecated
# MPI-2 C++ bindings are skipped. TANDEM_WITH_MPI is the outcome.
set(TANDEM_MPI AUTO CACHE STRING "mpirun tandem sweep: AUTO (when MPI is found), ON or OFF")
set_property(CACHE TANDEM_MPI PROPERTY STRINGS AUTO ON OFF)
set(TANDEM_WITH_MPI OFF)
if(TANDEM_MPI STREQUAL "AUTO" OR TANDEM_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(TANDEM_WITH_MPI ON)
  elseif(NOT TANDEM_MPI STREQUAL "AUTO")
    message(FATAL_ERROR "TANDEM_MPI is ON but CMake's FindMPI found no MPI: install Open MPI "
                        "(scripts/setup.sh, libopenmpi-dev) or configure with -DTANDEM_MPI=OFF")
  endif()
endif()
message(STATUS "tandem: mpirun tandem sweep ${TANDEM_WITH_MPI} (TANDEM_MPI=${TANDEM_MPI})")

# The Python module (issue 18, docs/python.md): on by default when CMake finds Python 3 with its
# headers and pybind11 (python3-dev, pybind11-dev); -DTANDEM_PYTHON=OFF builds everything else
# without it. The interpreter is /usr/bin/python3 unless Python3_EXECUTABLE names another (one
# with numpy: a pyenv python3 first on PATH may have none).
if(NOT DEFINED TANDEM_PYTHON OR TANDEM_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the tandem module")
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
endif()
set(tandem_python_found OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(tandem_python_found ON)
endif()
option(TANDEM_PYTHON "Build the Python module tandem (needs python3-dev and pybind11-dev)"
       ${tandem_python_found})
if(TANDEM_PYTHON AND NOT tandem_python_found)
  message(FATAL_ERROR "TANDEM_PYTHON is ON but Python 3 with its headers or pybind11 was not found: "
                      "install python3-dev and pybind11-dev (scripts/setup.sh) or configure with "
                      "-DTANDEM_PYTHON=OFF")
endif()
if(TANDEM_PYTHON)
  # The engine's static libraries are linked into the module, a shared object. Without semantic
  # interposition the compiler still inlines and calls directly as in the executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string's operator+ (GCC bug 105651).
  add_compile_options(-Wno-restrict)
endif()
if(TANDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)

configure_file(core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/version.hpp @ONLY)

if(TANDEM_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_library(tandem_catch_main OBJECT tests/catch_main.cpp)
  target_link_libraries(tandem_catch_main PUBLIC Catch2::Catch2)
endif()

# tandem_add_test(NAME SOURCES... LIBS ...): one Catch2 executable per test file.
function(tandem_add_test name)
  if(NOT TANDEM_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES} $<TARGET_OBJECTS:tandem_catch_main>)
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} Catch2::Catch2)
  target_compile_definitions(test_${name} PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  catch_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "TANDEM_BIN=$<TARGET_FILE:tandem>")
endfunction()

# tandem_add_benchmark(NAME SOURCES... LIBS ...)
function(tandem_add_benchmark name)
  if(NOT TANDEM_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(bench_${name} ${ARG_SOURCES})
  target_link_libraries(bench_${name} PRIVATE ${ARG_LIBS} benchmark::benchmark_main)
  target_compile_definitions(bench_${name} PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(core)
# Each discipline folder declares its library (tandem_<folder>) and its tests.
file(GLOB discipline_lists CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/disciplines/*/CMakeLists.txt)
list(SORT discipline_lists)
foreach(list_file ${discipline_lists})
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(disciplines)
add_subdirectory(optimizers)

add_subdirectory(app)
if(TANDEM_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
# Last: it instruments the libraries declared above.
if(TANDEM_FUZZ)
  add_subdirectory(fuzz)
endif()
