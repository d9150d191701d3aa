// The CUDA engine end to end at N = 1e6 (W&L, transposed): one full right-hand side (an Euler
// step: RHS kernel, fills, update, diagnostics reduction and its copy back), one Heun step, and
// the host<->device transfers (append from host arrays through pinned staging; download through
// the snapshot and copy stream), each timed on the host clock around synchronised calls.
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "common/backend.hpp"
#include "common/particle_engine.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::perf {
namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<ParticleEngine> engine_with(std::size_t n, Integrator integ, ParticleArrays& a) {
  std::mt19937 rng(3);
  a = test::random_cloud(rng, n, 0.05, 0.2);
  ParticleOptions o;
  o.integrator = integ;
  o.max_alpha_growth_per_step = 1e30;  // timing only: random clouds need not be well resolved
  auto e = make_particle_engine(Backend::cuda, o);
  e->append(a.view());
  return e;
}

void engine_step(benchmark::State& state, Integrator integ) {
  if (cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  ParticleArrays a;
  auto e = engine_with(std::size_t(state.range(0)), integ, a);
  e->step(1e-6, 0.0, {});  // warm-up
  for (auto _ : state) {
    const auto t0 = Clock::now();
    e->step(1e-6, 0.0, {});  // returns after the diagnostics came back: all work is done
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  state.SetLabel(cuda_device_info().name);
}
void BM_CudaEngineEulerStep(benchmark::State& s) { engine_step(s, Integrator::euler); }
void BM_CudaEngineHeunStep(benchmark::State& s) { engine_step(s, Integrator::heun); }
BENCHMARK(BM_CudaEngineEulerStep)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CudaEngineHeunStep)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_CudaAppend(benchmark::State& state) {
  if (cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  ParticleArrays a;
  auto e = engine_with(std::size_t(state.range(0)), Integrator::euler, a);
  double seconds = 0.0;
  for (auto _ : state) {
    e->clear();
    const auto t0 = Clock::now();
    e->append(a.view());
    e->diagnostics();  // synchronises the compute stream: the upload is complete
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(dt);
    seconds += dt;
  }
  const double bytes = double(state.range(0)) * 9 * 4;
  state.counters["bytes"] = bytes;
  state.counters["GB_per_s"] = bytes * double(state.iterations()) / seconds * 1e-9;
  state.SetLabel(cuda_device_info().name);
}
BENCHMARK(BM_CudaAppend)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_CudaDownload(benchmark::State& state) {
  if (cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  ParticleArrays a;
  auto e = engine_with(std::size_t(state.range(0)), Integrator::euler, a);
  e->begin_download();
  e->finish_download();
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    e->begin_download();
    benchmark::DoNotOptimize(e->finish_download().x);
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    state.SetIterationTime(dt);
    seconds += dt;
  }
  const double bytes = double(state.range(0)) * 9 * 4;
  state.counters["bytes"] = bytes;
  state.counters["GB_per_s"] = bytes * double(state.iterations()) / seconds * 1e-9;
  state.SetLabel(cuda_device_info().name);
}
BENCHMARK(BM_CudaDownload)->Arg(1000000)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rw::particles::perf
