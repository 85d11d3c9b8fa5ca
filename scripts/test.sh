#!/usr/bin/env bash
# Set-up, Release build and the whole test suite; then the same suite once more under
# AddressSanitizer and UndefinedBehaviorSanitizer; then the libFuzzer targets for about a minute.
# Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
bash scripts/setup.sh
# Ninja keeps both cores busy across directories (new build trees only: CMake keeps the generator
# an existing build directory was made with).
export CMAKE_GENERATOR=Ninja

echo "== Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# -O1 -g1: line tables are enough for the sanitizers' stack traces, and the build takes about
# half the time of -O2 -g.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DTANDEM_SANITIZE=ON \
  -DTANDEM_BENCHMARKS=OFF > /dev/null
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs"

echo "== Fuzzing: libFuzzer targets of the input readers (clang, build-fuzz)"
# About 20 s per target after the clang build of what they link; fuzz/README.md.
bash fuzz/run.sh
