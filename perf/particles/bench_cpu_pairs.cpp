// OpenMP pair throughput (velocity + transposed stretching, W&L kernel) versus N. Counters:
// interactions/s, GFLOP/s at the declared flops per pair (common/vortex_kernels.hpp), fraction of
// the CPU FP32 FMA peak measured in this process (peaks.hpp). Wall-clock time (all threads).
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <random>

#include "common/vortex_kernels.hpp"
#include "cpu/particles/pair_interactions.hpp"
#include "perf/particles/peaks.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::perf {
namespace {

void cpu_pairs(benchmark::State& state, cpu::PairMode mode, int flops) {
  const std::size_t n = std::size_t(state.range(0));
  std::mt19937 rng(1);
  const ParticleArrays a = test::random_cloud(rng, n, 0.05, 0.2);
  std::vector<float> u(n), v(n), w(n), dx(n), dy(n), dz(n);
  const cpu::SourceArrays s{a.x.data(),       a.y.data(),       a.z.data(),     a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), a.sigma.data(), n};
  const cpu::TargetArrays t{a.x.data(),       a.y.data(),       a.z.data(), a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), n};
  cpu::PairOutputs o{u.data(), v.data(), w.data(), dx.data(), dy.data(), dz.data()};
  std::array<std::vector<float>, 9> g;
  if (mode == cpu::PairMode::gradient)
    for (int k = 0; k < 9; ++k) {
      g[k].assign(n, 0.0f);
      o.grad[k] = g[k].data();
    }
  cpu::pair_interactions(Kernel::winckelmans_leonard, mode, s, t, o);  // warm-up
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    cpu::pair_interactions(Kernel::winckelmans_leonard, mode, s, t, o);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt);
    seconds += dt;
    benchmark::DoNotOptimize(u.data());
  }
  const double pairs_per_s = double(n) * double(n) * double(state.iterations()) / seconds;
  const double peak = cpu_fp32_peak_flops();
  state.counters["interactions_per_s"] = pairs_per_s;
  state.counters["gflops"] = pairs_per_s * flops * 1e-9;
  state.counters["peak_gflops"] = peak * 1e-9;
  state.counters["fraction_of_peak"] = pairs_per_s * flops / peak;
}

void BM_CpuPairsTransposed(benchmark::State& s) {
  cpu_pairs(s, cpu::PairMode::transposed, kFlopsVelocityStretching);
}
void BM_CpuPairsVelocity(benchmark::State& s) {
  cpu_pairs(s, cpu::PairMode::velocity, kFlopsVelocity);
}
// Velocity and its full gradient at the particles (what the vorticity relaxation sums).
void BM_CpuPairsGradient(benchmark::State& s) {
  cpu_pairs(s, cpu::PairMode::gradient, kFlopsVelocityGradient);
}
BENCHMARK(BM_CpuPairsGradient)->Arg(1 << 14)->UseManualTime();
BENCHMARK(BM_CpuPairsTransposed)->RangeMultiplier(2)->Range(1 << 10, 1 << 15)->UseManualTime();
BENCHMARK(BM_CpuPairsVelocity)->RangeMultiplier(2)->Range(1 << 12, 1 << 15)->UseManualTime();

void BM_CpuFp32Peak(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cpu_fp32_peak_flops());
  state.counters["peak_gflops"] = cpu_fp32_peak_flops() * 1e-9;
}
BENCHMARK(BM_CpuFp32Peak)->Iterations(1);

}  // namespace
}  // namespace rw::particles::perf
