#!/usr/bin/env bash
# One pass over everything the particle engine needs from a GPU machine: the card, the test suite
# (CUDA instances vs the FP64 reference), the benchmarks (CPU and CUDA side by side, JSON), and a
# memcheck pass over the CUDA engine tests. Usage: run_gpu_suite.sh BIN_DIR OUT_DIR
# (BIN_DIR holds particle_tests, bench_particles and their shared libraries under lib/).
set -uo pipefail
bin=$1
out=$2
export LD_LIBRARY_PATH=$bin/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
nvidia-smi --query-gpu=name,clocks.sm,clocks.max.sm,power.limit,driver_version --format=csv \
  | tee "$out/card.txt"
"$bin/particle_tests" 2>&1 | tee "$out/tests.log" | grep -E "measured|FAILED|PASSED|Failure" | head -40
"$bin/bench_particles" --benchmark_filter='Cuda' --benchmark_min_time=0.3 \
  --benchmark_repetitions=${RW_BENCH_REPETITIONS:-3} --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_cuda.json" --benchmark_out_format=json 2>&1 \
  | tee "$out/bench_cuda.txt" | grep -E "median|Peak|Engine|Append|Download" | cut -c1-220
"$bin/bench_particles" --benchmark_filter='Cpu' --benchmark_min_time=0.3 \
  --benchmark_out="$out/bench_cpu.json" --benchmark_out_format=json 2>&1 \
  | tee "$out/bench_cpu.txt" | tail -12 | cut -c1-220
if command -v compute-sanitizer >/dev/null; then
  timeout ${RW_MEMCHECK_TIMEOUT_S:-150} compute-sanitizer --tool memcheck "$bin/particle_tests" \
    --gtest_filter='Backends/EngineParity.*/cuda:Backends/TimeIntegration.*/cuda:CudaPairKernels.*' 2>&1 \
    | tail -5 | tee "$out/memcheck.txt"
fi
