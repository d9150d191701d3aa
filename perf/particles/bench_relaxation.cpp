// What the vorticity relaxation adds to a Heun step (the coupled cases' integrator), side by side
// in one run, per backend: the plain step; the step relaxing inside its last stage
// (ParticleEngine::set_relaxation: that stage sums the full gradient instead of the stretching);
// and the step followed by a pass of its own (relax_to_vorticity: download, gradient pass at the
// particles, upload), the coupled solver's way before. Random W&L cloud, transposed stretching.
// Arguments: backend (0 cpu, 1 cuda), variant (0 plain, 1 inside, 2 own pass), N.
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "common/backend.hpp"
#include "common/particle_engine.hpp"
#include "cpu/particles/vorticity_relaxation.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::perf {
namespace {

void BM_HeunStepRelaxation(benchmark::State& state) {
  const Backend backend = state.range(0) == 0 ? Backend::cpu : Backend::cuda;
  const int variant = int(state.range(1));
  const std::size_t n = std::size_t(state.range(2));
  if (backend == Backend::cuda && cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  std::mt19937 rng(4);
  const ParticleArrays a = test::random_cloud(rng, n, 0.05, 0.2);
  ParticleOptions o;
  o.integrator = Integrator::heun;
  o.max_alpha_growth_per_step = 1e30;  // timing only: random clouds need not be well resolved
  auto e = make_particle_engine(backend, o);
  e->append(a.view());
  e->set_relaxation(variant == 1 ? 0.3 : 0.0);
  e->step(1e-6, 0.0, {});  // warm-up
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    e->step(1e-6, 0.0, {});  // returns after the diagnostics came back: all work is done
    if (variant == 2) relax_to_vorticity(*e, 0.3);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["particles"] = double(n);
}
BENCHMARK(BM_HeunStepRelaxation)
    ->ArgsProduct({{0}, {0, 1, 2}, {4096, 8192}})
    ->ArgsProduct({{1}, {0, 1, 2}, {131072}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rw::particles::perf
