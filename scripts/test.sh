#!/usr/bin/env bash
# Installs what is needed, builds, and runs the whole test suite (GPU tests skip without a device).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
ctest --test-dir "${RW_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" "$@"
