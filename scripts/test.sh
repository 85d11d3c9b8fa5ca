#!/usr/bin/env bash
# Set-up, Release build and the whole test suite; then a clang build under AddressSanitizer and
# UndefinedBehaviorSanitizer that runs the same suite and, from the same build, the libFuzzer
# targets for about a minute. Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
bash scripts/setup.sh
# Ninja keeps both cores busy across directories (new build trees only: CMake keeps the generator
# an existing build directory was made with).
export CMAKE_GENERATOR=Ninja
# ccache when installed (scripts/setup.sh installs it). CCACHE_BASEDIR and CCACHE_NOHASHDIR make
# the compiler's paths and working directory relative to the repository, so that a clone in
# another directory hits the objects of this one; both are read at compile time. An empty
# launcher clears one an existing build directory has, if ccache is gone.
launcher=""
if command -v ccache > /dev/null; then
  launcher=ccache
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
fi

echo "== Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" > /dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer: clang build, tests, fuzz targets"
# One clang build for the tests under the sanitizers and for the fuzz stage below: every library
# is compiled once, with -fsanitize=fuzzer-no-link,address,undefined (fuzz/CMakeLists.txt).
# -O1 -g1: line tables are enough for the sanitizers' stack traces, and the build takes about
# half the time of -O2 -g; assertions stay on, as the fuzz targets need. A build-sanitize made
# with another compiler (GCC, before) is configured afresh: CMake keeps an existing cache's one.
# MPI and the Python module are tested in the Release build only: mpirun's and the interpreter's
# own allocations are not the sanitizers' to check.
fresh=()
if [ -f build-sanitize/CMakeCache.txt ] &&
  ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' build-sanitize/CMakeCache.txt; then
  fresh=(--fresh)
fi
CC=clang CXX=clang++ cmake "${fresh[@]}" -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTANDEM_SANITIZE=ON -DTANDEM_FUZZ=ON \
  -DTANDEM_BENCHMARKS=OFF -DTANDEM_MPI=OFF -DTANDEM_PYTHON=OFF \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" > /dev/null
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs"

echo "== Fuzzing: libFuzzer targets of the input readers (build-sanitize)"
# About 20 s per target; the build above already made them (fuzz/README.md).
TANDEM_FUZZ_BUILD=build-sanitize bash fuzz/run.sh
