#!/usr/bin/env bash
# Installs what is needed, builds, and runs the default case (Caradonna-Tung hover) into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
case_file=${1:-cases/caradonna_tung_hover.yaml}
./build/cpu/app/rotorwake --version
./build/cpu/app/rotorwake run "$case_file" --out "out/$(basename "$case_file" .yaml)"
