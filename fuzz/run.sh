#!/usr/bin/env bash
# The fuzz stage of scripts/test.sh (fuzz/README.md): a clang build of the libFuzzer targets,
# then each target for a fixed time over the seed corpus (the shipped configs) and the regression
# inputs in fuzz/corpus/<target>/. A crash, a sanitizer report, a leak, a timeout or running out of
# memory exits non-zero; the input that did it is saved in <build>/artifacts/.
# TANDEM_FUZZ_SECONDS sets the time per target (20 s). TANDEM_FUZZ_BUILD names the build
# directory (build-fuzz): one already configured with TANDEM_FUZZ=ON (scripts/test.sh passes its
# clang sanitizer build, build-sanitize) is used as it is configured; a new one is configured here.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
seconds="${TANDEM_FUZZ_SECONDS:-20}"
build="${TANDEM_FUZZ_BUILD:-build-fuzz}"
export CMAKE_GENERATOR=Ninja
start=$SECONDS

# ccache when installed; scripts/test.sh says why the two variables (read at compile time).
launcher=""
if command -v ccache > /dev/null; then
  launcher=ccache
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
fi
if [ -f "$build/CMakeCache.txt" ]; then
  if ! grep -q '^TANDEM_FUZZ:BOOL=ON$' "$build/CMakeCache.txt"; then
    echo "fuzz: $build is configured without TANDEM_FUZZ=ON; configure it with" \
      "-DTANDEM_FUZZ=ON (clang) or set TANDEM_FUZZ_BUILD to another directory" >&2
    exit 1
  fi
else
  # -O1 -g1 as in the sanitizer stage; assertions stay on, so a broken invariant is a crash.
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DTANDEM_FUZZ=ON -DTANDEM_TESTS=OFF \
    -DTANDEM_BENCHMARKS=OFF -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" > /dev/null
fi
# Only the fuzz targets and the libraries they link (not the app, the optimizers or the tests);
# nothing to do when scripts/test.sh has just built the whole of build-sanitize.
cmake --build "$build" -j"$jobs" --target tandem_fuzz
build_seconds=$((SECONDS - start))

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
artifacts="$build/artifacts"
mkdir -p "$artifacts"
# The eval target reads the discipline from the first line: each configs/eval file is prefixed
# with its own name ("aileron_given_edge" runs aileron, fuzz_eval.cpp).
mkdir -p "$work/seeds-eval"
for file in configs/eval/*.json; do
  name="$(basename "$file" .json)"
  { echo "$name"; cat "$file"; } > "$work/seeds-eval/$name.json"
done
declare -A seeds=([config]="configs" [study]="configs/studies" [eval]="$work/seeds-eval")

summary=""
failed=0
run_start=$SECONDS
for target in config study eval; do
  # New inputs go to the first directory (a scratch one); the others are only read.
  mkdir -p "$work/new-$target" "fuzz/corpus/$target"
  log="$work/$target.log"
  status=ok
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
    "$work/new-$target" "fuzz/corpus/$target" ${seeds[$target]} > "$log" 2>&1 || status=FAILED
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  summary+="$target ${runs:-?} runs $status, "
  if [ "$status" != ok ]; then
    failed=1
    echo "fuzz: fuzz_$target failed; its log ends with:"
    tail -n 60 "$log"
  fi
done
run_seconds=$((SECONDS - run_start))

echo "fuzz: ${summary}build ${build_seconds} s, fuzzing ${run_seconds} s"
if [ "$failed" -ne 0 ]; then
  echo "fuzz: FAILED; the inputs are in $artifacts/ (keep each as fuzz/corpus/<target>/<name>)"
  exit 1
fi
