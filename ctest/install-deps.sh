#!/usr/bin/env bash
# Installs the Debian packages ep1d needs, and nothing that is already there.
# Called by both README commands and by .ci/run. Idempotent; needs root (or sudo).
set -euo pipefail

packages=(
  cmake ninja-build g++ clang        # toolchain (clang: libFuzzer targets)
  libclang-rt-14-dev                 # libFuzzer + the clang sanitizer runtimes (only Recommended by clang-14)
  libgtest-dev libgmock-dev          # GoogleTest
  libbenchmark-dev                   # Google Benchmark
  libeigen3-dev                      # Eigen (fixed-size 4x4 eigen-projection)
  nlohmann-json3-dev                 # JSON scenes and outputs
  libboost-dev                       # Boost.Math (header-only: roots, quadrature)
  python3-matplotlib                 # report plots (Debian's /usr/bin/python3)
  python3-numpy                      # the external-scheme example (verification/examples/python-godunov)
  valgrind                           # instruction counts for the performance report
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
