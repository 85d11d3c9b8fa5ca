#!/usr/bin/env bash
# Installs every Debian 12 package tandem needs to build, test and plot. Safe to run twice:
# packages already present are skipped, and apt is only called when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev coinor-libipopt-dev libnlopt-cxx-dev nlohmann-json3-dev libspdlog-dev
  catch2 libcli11-dev libbenchmark-dev libsqlite3-dev
  python3 python3-matplotlib
  # `mpirun tandem sweep` (issue 17): Open MPI, found by CMake's FindMPI.
  libopenmpi-dev openmpi-bin
  # The Python module (issue 18): pybind11 and the headers, numpy and pandas for its arrays and
  # frames, pytest for its tests, scipy for scripts/example_scipy_optimize.py.
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-scipy
  # The fuzz stage of scripts/test.sh: -fsanitize=fuzzer,address,undefined needs clang's runtime
  # libraries (libclang-rt-14-dev), which clang does not pull in without recommends.
  clang libclang-rt-14-dev libfuzzer-14-dev
  # Optional: scripts/test.sh and scripts/run.sh compile through it when it is there.
  ccache
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
