#!/usr/bin/env bash
# Set-up, Release build and the main job: converge the Wigeon design point.
# Usage: bash scripts/run.sh [CONFIG]   (default configs/wigeon.json)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# Ninja keeps both cores busy across directories (new build trees only: CMake keeps the generator
# an existing build directory was made with).
export CMAKE_GENERATOR=Ninja
# ccache when installed, shared with scripts/test.sh's build (which says why the two variables).
launcher=""
if command -v ccache > /dev/null; then
  launcher=ccache
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" > /dev/null
cmake --build build -j"$(nproc)" --target tandem
./build/app/tandem converge "${1:-configs/wigeon.json}" --output build/wigeon_result.json
