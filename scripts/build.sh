#!/usr/bin/env bash
# Configures (once) and builds rotorwake in build/ (or $RW_BUILD_DIR). A second run only rebuilds
# what changed. The CUDA backend is compiled whenever nvcc is found.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${RW_BUILD_DIR:-build}
if ! command -v nvcc >/dev/null 2>&1 && [ -x /usr/local/cuda/bin/nvcc ]; then
  export PATH=/usr/local/cuda/bin:$PATH
fi
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${RW_BUILD_TYPE:-Release}" ${RW_CMAKE_ARGS:-}
fi
cmake --build "$build_dir" --parallel "${RW_JOBS:-$(nproc)}" "$@"
