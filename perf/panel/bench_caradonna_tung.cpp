// Caradonna-Tung hover (8 deg, 1250 rpm; 8 x 24 panels per blade, 5 deg steps): time per step
// of the whole unsteady panel/particle solver after a given wake age, reported as seconds per
// revolution at the particle count that age gives, with the share of each part of the step.
//
//   bench_panel --benchmark_format=json            (all)
//   bench_panel --benchmark_filter='cuda'          (GPU only)
// Protocol: the wake is grown untimed to the requested age, then each benchmark iteration is one
// solver step (the particle count grows by 2 x 97 per step, <2 % over the timed steps); the
// reported per-part shares come from the solver's own timers over the timed steps. The device
// (or "cpu" with the OpenMP thread count) is named in the counters' label.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "common/backend.hpp"
#include "common/units.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "tests/panel/caradonna_tung_case.hpp"

namespace {

using rw::Backend;

void BM_CaradonnaTungStep(benchmark::State& state) {
  const Backend backend = state.range(0) == 0 ? Backend::cpu : Backend::cuda;
  if (backend == Backend::cuda && rw::cuda_device_info().device_count == 0) {
    state.SkipWithError(("no CUDA device: " + rw::cuda_device_info().error).c_str());
    return;
  }
  const int warm_steps = static_cast<int>(state.range(1));
  rw::Case c = rw::panel::testing::caradonna_tung(8.0, 8, 24, 5.0, 10.0);
  c.wake.core_size_factor = 2.0;
  rw::panel::RotorSolver s(c, backend);
  for (int k = 0; k < warm_steps; ++k) s.advance();
  const rw::panel::StepTimings t0 = s.timings();
  const std::size_t n0 = s.wake()->count();
  int steps = 0;
  for (auto _ : state) {
    s.advance();
    ++steps;
  }
  const rw::panel::StepTimings t1 = s.timings();
  const double total = t1.total() - t0.total();
  const double steps_per_rev = 2.0 * rw::pi / c.discretisation.azimuth_step;
  state.counters["particles"] = static_cast<double>(n0 + s.wake()->count()) / 2.0;
  state.counters["s_per_rev"] = total / steps * steps_per_rev;
  state.counters["share_particles"] = (t1.particles - t0.particles) / total;
  state.counters["share_panel_field"] = (t1.panel_field - t0.panel_field) / total;
  state.counters["share_wake_on_blades"] = (t1.wake_on_blades - t0.wake_on_blades) / total;
  state.counters["share_markers"] = (t1.markers - t0.markers) / total;
  state.counters["share_influence"] = (t1.influence - t0.influence) / total;
  state.counters["share_solve_loads"] = (t1.solve_loads - t0.solve_loads) / total;
  state.counters["share_geometry"] = (t1.geometry - t0.geometry) / total;
  state.SetLabel(backend == Backend::cuda
                     ? rw::cuda_device_info().name
                     : "cpu, " + std::to_string(omp_get_max_threads()) + " threads");
}

// Wake ages 0.25, 0.5, 1 and 2 revolutions (18 ... 144 steps of 5 deg).
BENCHMARK(BM_CaradonnaTungStep)
    ->ArgsProduct({{0, 1}, {18, 36, 72, 144}})
    ->ArgNames({"cuda", "warm_steps"})
    ->Iterations(6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
