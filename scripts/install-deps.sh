#!/usr/bin/env bash
# Installs the Debian 12 packages rotorwake builds and tests with. Idempotent: apt skips what is there.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev          # dense/sparse linear algebra (beam, panel solve) and Eigen's FFT module
  libyaml-cpp-dev        # case files, with line/column marks for error messages
  nlohmann-json3-dev     # summary.json and machine-readable benchmark lines
  libcli11-dev           # command-line parsing with subcommands
  libgtest-dev libgmock-dev googletest   # unit and verification tests through CTest
  libbenchmark-dev       # perf/ benchmarks
  python3-matplotlib python3-numpy python3-h5py  # plotting helpers, reference-data conversion
  python3-vtk9           # tests read the .vtp/.pvd output with VTK's own XML reader
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
