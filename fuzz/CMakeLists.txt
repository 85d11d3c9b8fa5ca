# libFuzzer targets (issue 21): the config reader, the study reader and tandem eval's input
# readers. Built only with TANDEM_FUZZ=ON and clang; fuzz/README.md says how to run them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TANDEM_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

# Every library is built with coverage instrumentation for the fuzzer and with the sanitizers;
# only the fuzz executables link libFuzzer's main. UBSan aborts on the first report, so that
# libFuzzer counts it as a crash. With TANDEM_SANITIZE=ON (the sanitizer stage of
# scripts/test.sh, which runs the tests and the fuzz targets from one build) every target already
# has the same sanitizer flags, and the test executables link the libraries' coverage callbacks
# from the ASan runtime (its default, empty ones), not from libFuzzer.
if(TANDEM_SANITIZE)
  set(tandem_fuzz_sanitizers)
else()
  set(tandem_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all
                             -fno-omit-frame-pointer)
endif()
function(tandem_fuzz_instrument dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC|SHARED|OBJECT)_LIBRARY$")
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link ${tandem_fuzz_sanitizers})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir ${subdirs})
    tandem_fuzz_instrument(${subdir})
  endforeach()
endfunction()
tandem_fuzz_instrument(${PROJECT_SOURCE_DIR})

add_custom_target(tandem_fuzz)
foreach(name config study eval)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${tandem_fuzz_sanitizers})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE tandem_disciplines)
  target_compile_definitions(fuzz_${name} PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(tandem_fuzz fuzz_${name})
endforeach()
target_link_libraries(fuzz_study PRIVATE tandem_sweep)
