// CPU FP32 peak by measurement: each thread keeps 16 independent vector accumulators (enough to
// cover FMA latency x throughput on current x86 cores) and runs a*x+b on them; built with
// -ffp-contract=fast and cloned per instruction set, like the particle kernels.
#include <omp.h>

#include <chrono>

#include "perf/particles/peaks.hpp"

namespace rw::particles::perf {
namespace {

typedef float v16 __attribute__((vector_size(64)));
constexpr int kChains = 16;
constexpr long kIterations = 20000000;

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) float fma_loop(
    float seed) {
  v16 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = v16{} + seed * float(c + 1);
  const v16 a = v16{} + 0.999999f, b = v16{} + 1e-7f;
  for (long i = 0; i < kIterations; ++i) {
#pragma GCC unroll 16
    for (int c = 0; c < kChains; ++c) acc[c] = acc[c] * a + b;
  }
  float s = 0.0f;
  for (int c = 0; c < kChains; ++c)
    for (int l = 0; l < 16; ++l) s += acc[c][l];
  return s;
}

}  // namespace

double cpu_fp32_peak_flops() {
  static const double peak = [] {
    fma_loop(1.0f);  // warm-up: clocks up, clone resolved
    const auto t0 = std::chrono::steady_clock::now();
    int threads = 1;
    float sink = 0.0f;
#pragma omp parallel reduction(+ : sink)
    {
#pragma omp single
      threads = omp_get_num_threads();
      sink += fma_loop(float(omp_get_thread_num() + 1));
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    volatile float keep = sink;
    (void)keep;
    return double(threads) * kIterations * kChains * 16 * 2.0 / s;
  }();
  return peak;
}

}  // namespace rw::particles::perf
