// Cost of the structural model per coupled time step: one BDF2 step of the BO105 model blade at
// 1050 rpm under a flapping section load that changes every step (1 deg azimuth steps), and one
// steady solve from the undeformed state. Counters: Newton iterations per step.
#include <benchmark/benchmark.h>

#include <cmath>

#include "common/units.hpp"
#include "cpu/beam/bo105_blade.hpp"

namespace {

using rw::beam::V3;

// Lift-like load: 200 N/m at the tip, linear in r, flapwise, at 4 % chord ahead of the reference
// axis, modulated once per revolution (20 %), as the aerodynamics would hand it over.
void apply_loads(rw::beam::BladeStructure& blade, double psi) {
  std::vector<double> r{blade.root_radius(), blade.tip_radius()};
  std::vector<V3<double>> f, m(2), off(2, V3<double>{0.0, 0.04 * 0.121, 0.0});
  const double mod = 1.0 + 0.2 * std::sin(psi);
  for (double x : r) f.push_back({0.0, -10.0 * x * mod, 100.0 * x * mod});
  blade.set_section_loads(r, f, m, off);
}

// Args: elements, Jacobian reuse across steps (1) or a fresh Jacobian every iteration (0).
void BM_BeamDynamicStep(benchmark::State& state) {
  rw::beam::BladeStructure blade(rw::beam::bo105_model(static_cast<int>(state.range(0))));
  blade.set_jacobian_reuse(state.range(1) != 0);
  apply_loads(blade, 0.0);
  blade.steady(5);
  const double omega = rw::rpm_to_rad_s(rw::beam::kBo105NominalRpm);
  const double dpsi = 1.0 * rw::deg, dt = dpsi / omega;
  double psi = 0.0;
  long iterations = 0, jacobians = 0, steps = 0;
  for (int k = 0; k < 10; ++k) {  // warm-up: leave the start-up step behind
    psi += dpsi;
    apply_loads(blade, psi);
    blade.advance(dt);
  }
  for (auto _ : state) {
    psi += dpsi;
    apply_loads(blade, psi);
    const rw::beam::NewtonReport rep = blade.advance(dt);
    iterations += rep.iterations;
    jacobians += rep.jacobians;
    ++steps;
  }
  state.counters["newton_per_step"] = static_cast<double>(iterations) / steps;
  state.counters["jacobians_per_step"] = static_cast<double>(jacobians) / steps;
  state.counters["unknowns"] = blade.system().n_unknowns();
}
BENCHMARK(BM_BeamDynamicStep)
    ->ArgsProduct({{10, 20, 40}, {1, 0}})
    ->ArgNames({"elements", "reuse"})
    ->Unit(benchmark::kMicrosecond);

void BM_BeamSteadySolve(benchmark::State& state) {
  long iterations = 0, solves = 0;
  for (auto _ : state) {
    rw::beam::BladeStructure blade(rw::beam::bo105_model(static_cast<int>(state.range(0))));
    apply_loads(blade, 0.0);
    // From the undeformed blade at rest: rotor speed and loads raised over 5 Newton solves.
    iterations += blade.steady(5).total_iterations;
    ++solves;
  }
  state.counters["newton_per_solve"] = static_cast<double>(iterations) / solves;
}
BENCHMARK(BM_BeamSteadySolve)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->ArgName("elements")
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
