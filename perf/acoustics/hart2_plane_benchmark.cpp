// Cost of Farassat 1A noise on the HART II microphone plane: 4 blades of 10 x 30 mean-surface
// panels (each with upper and lower virtual thickness panels and a loading source: 3600 acoustic
// elements), 360 source steps per revolution (1 deg), 221 observers (13 x 17 plane 2.215 m below
// the hub, 0.5 m spacing), 512 observer samples per revolution (BPF harmonic 40 of 4 blades is
// bin 160 < 256), wind-tunnel frame at the HART II baseline (V = 32.9 m/s, Omega = 109.12 rad/s).
// The pressure-jump field is a smooth stand-in with an azimuthal variation: cost does not depend
// on the values. Threads: the benchmark argument (OpenMP over observers).
//
// Protocol: warm-up run, then Google Benchmark repetitions; report the median. Counters:
// element_samples/s = elements x steps x observers per second (each costs one delay, one kernel
// and its share of the interpolation), and seconds per revolution of the full plane.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>

#include "common/units.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/acoustics/rigid_blade_surface.hpp"

namespace rw::acoustics {
namespace {

struct Hart2Problem {
  Medium medium{1.2055, 341.7};
  HubMotion motion = wind_tunnel_frame(Vec3{32.9, 0.0, 0.0});
  SurfaceSourceHistory history;
  ObserverSet plane;
  ObserverTimeGrid grid;
  Hart2Problem() {
    RigidBladeRotor r;
    r.blade_count = 4;
    r.radius_m = 2.0;
    r.root_cutout_m = 0.44;
    r.chord_m = 0.121;
    r.thickness_ratio = 0.12;
    r.pitch_rad = 8.0 * deg;
    r.omega_rad_s = 109.12;
    r.chordwise_panels = 10;
    r.spanwise_panels = 30;
    const double chord = r.chord_m;
    history = rigid_blade_history(r, 360, [chord](int, int idx, double psi) {
      const double x = (idx % 10 + 0.5) / 10.0;  // chord fraction of the panel
      return 3000.0 * (1.0 + 0.3 * std::sin(psi)) * std::sqrt((1.0 - x) / x) * chord / 0.121;
    });
    plane = plane_observers(Vec3{0.0, 0.0, -2.215}, Vec3{1.0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, 4.0,
                            3.0, 17, 13);
    grid.n_samples = 512;
  }
};

const Hart2Problem& problem() {
  static const Hart2Problem p;
  return p;
}

void BM_Hart2PlaneSourcesAndNoise(benchmark::State& state) {
  const Hart2Problem& p = problem();
  omp_set_num_threads(static_cast<int>(state.range(0)));
  std::size_t elements = 0;
  for (auto _ : state) {
    const EmissionSet es = surface_emission(p.history, p.medium, p.motion);
    const NoiseResult res = evaluate_noise(es, p.plane, p.medium, p.motion, p.grid);
    benchmark::DoNotOptimize(res.signals.back().loading_pa.back());
    elements = es.thickness_elements() + es.loading_elements();
  }
  const double work = static_cast<double>(elements) * 360.0 * p.plane.positions_m.size();
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["elements"] = static_cast<double>(elements);
  state.counters["element_samples_per_s"] =
      benchmark::Counter(work, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Hart2PlaneSourcesAndNoise)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime();

void BM_Hart2PlaneNoiseOnly(benchmark::State& state) {
  const Hart2Problem& p = problem();
  omp_set_num_threads(static_cast<int>(state.range(0)));
  const EmissionSet es = surface_emission(p.history, p.medium, p.motion);
  for (auto _ : state) {
    const NoiseResult res = evaluate_noise(es, p.plane, p.medium, p.motion, p.grid);
    benchmark::DoNotOptimize(res.signals.back().loading_pa.back());
  }
  const double work = static_cast<double>(es.thickness_elements() + es.loading_elements()) * 360.0 *
                      p.plane.positions_m.size();
  state.counters["element_samples_per_s"] =
      benchmark::Counter(work, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Hart2PlaneNoiseOnly)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace rw::acoustics

BENCHMARK_MAIN();
