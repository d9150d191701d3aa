#!/usr/bin/env bash
# Every GPU check and timing of the project in one pass, for a machine with a GPU but none of the
# build's packages: pack the programs first with
#   scripts/pack-binaries.sh PACK build/tests/particles/particle_tests build/perf/bench_particles \
#     build/tests/panel/rw_panel_tests build/perf/bench_panel build/cpu/app/rotorwake
# then run, from the repository root there:  bash perf/gpu_suite.sh PACK OUT_DIR
set -uo pipefail
bin=$(cd "$1" && pwd)
out=$2
mkdir -p "$out"
export LD_LIBRARY_PATH=$bin/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
# Tests find reference data through the source path compiled into them.
src=$(cat "$bin/source_dir" 2>/dev/null)
if [ -n "$src" ] && [ ! -e "$src" ]; then mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; fi

echo "== card"; nvidia-smi --query-gpu=name,clocks.sm,clocks.max.sm,power.limit,driver_version --format=csv
echo "== particle engine"
RW_MEMCHECK_TIMEOUT_S=${RW_MEMCHECK_TIMEOUT_S:-60} bash perf/particles/run_gpu_suite.sh "$bin" "$out"
echo "== panel method: CPU/CUDA parity"
"$bin/rw_panel_tests" --gtest_filter='BackendParity.*' 2>&1 | tee "$out/panel_parity.log" | tail -8
echo "== panel method: Caradonna-Tung step time, CPU and CUDA"
"$bin/bench_panel" --benchmark_min_time=0.1 --benchmark_out="$out/bench_panel.json" \
  --benchmark_out_format=json 2>&1 | tee "$out/bench_panel.txt" | tail -12 | cut -c1-200
echo "== rotorwake run, default case, both backends"
for b in cuda cpu; do
  /usr/bin/time -f "$b: %e s wall" "$bin/rotorwake" run cases/caradonna_tung_hover.yaml \
    --backend $b --out "$out/ct_$b" > "$out/ct_$b.log" 2>&1
  tail -2 "$out/ct_$b.log"
  grep -o '"CT": [0-9.e-]*' "$out/ct_$b/summary.json"
done
echo "== panel method: production-size Caradonna-Tung on CUDA (8 x 24 panels, 5 deg, 4 revolutions)"
if [ -x "$bin/validate_caradonna_tung" ]; then
  for collective in 8; do
    timeout ${RW_VALIDATE_TIMEOUT_S:-150} "$bin/validate_caradonna_tung" $collective 8 24 5 4 cuda 2 2>&1 \
      | tee "$out/validate_ct_$collective.txt" | tail -12
  done
fi
