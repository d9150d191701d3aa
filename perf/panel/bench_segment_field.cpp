// Field of the blades' vortex lattice at the wake particles on the CPU (OpenMP): throughput of
// PanelKernels::add_field_at_particles in segment-particle pairs per second, with and without the
// velocity gradient. This kernel is most of a CPU rotor step (the share_panel_field of
// bench_panel), so its pairs/s sets the CPU's seconds per revolution.
//
//   OMP_NUM_THREADS=2 bench_segment_field --benchmark_repetitions=5
// Setup: 4 blades of 10 x 30 rings plus one row of near-wake strip rings each (radius 1 m, chord
// 0.1 m, twisted and cambered), shared edges merged as the rotor solver does (about 2 800
// segments); particles spread in the wake cylinder below the disc, cores 1 to 3 cm.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/particle_types.hpp"
#include "common/units.hpp"
#include "cpu/panel/panel_kernels.hpp"

namespace {

using rw::Vec3;
using rw::panel::SegmentSet;

SegmentSet rotor_lattice(int blades, int chordwise, int spanwise) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> gamma(-0.5, 0.5);
  const double radius = 1.0, root = 0.2, chord = 0.1, core = 0.01;
  SegmentSet rings;
  for (int b = 0; b < blades; ++b) {
    const double psi = 2.0 * rw::pi * b / blades;
    const Vec3 er{std::cos(psi), std::sin(psi), 0.0}, et{-std::sin(psi), std::cos(psi), 0.0};
    // Node (i, j): chordwise i (the extra row i = chordwise + 1 is the strip behind the trailing
    // edge), spanwise j; 8 deg of linear twist and a parabolic camber line.
    const auto node = [&](int i, int j) {
      const double r = root + (radius - root) * j / spanwise;
      const double s = double(i) / chordwise;
      const double theta = (8.0 - 8.0 * (r - root) / (radius - root)) * rw::pi / 180.0;
      const double x = chord * (0.25 - s), zc = 0.04 * chord * s * (1.0 - s);
      return er * r + et * (x * std::cos(theta)) + Vec3{0.0, 0.0, -x * std::sin(theta) + zc};
    };
    for (int j = 0; j < spanwise; ++j)
      for (int i = 0; i <= chordwise; ++i)
        rings.add_ring(node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1), gamma(rng),
                       core);
  }
  return rw::panel::merge_shared_edges(rings);
}

void BM_SegmentField(benchmark::State& state) {
  const bool gradient = state.range(0) != 0;
  const std::size_t n = static_cast<std::size_t>(state.range(1));
  const SegmentSet seg = rotor_lattice(4, 10, 30);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<float> x(n), y(n), z(n), sigma(n), u(n), v(n), w(n);
  std::vector<std::vector<float>> grad(9, std::vector<float>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 1.1 * std::sqrt(u01(rng)), psi = 2.0 * rw::pi * u01(rng);
    x[i] = static_cast<float>(r * std::cos(psi));
    y[i] = static_cast<float>(r * std::sin(psi));
    z[i] = static_cast<float>(-0.5 * u01(rng) + 0.02);
    sigma[i] = static_cast<float>(0.01 + 0.02 * u01(rng));
  }
  rw::particles::ParticleArraysView p;
  p.x = x.data();
  p.y = y.data();
  p.z = z.data();
  p.sigma = sigma.data();
  p.count = n;
  rw::particles::MutableVelocityView out;
  out.u = u.data();
  out.v = v.data();
  out.w = w.data();
  for (int k = 0; k < 9; ++k) out.grad[k] = grad[k].data();
  out.count = n;
  auto kernels = rw::panel::make_cpu_panel_kernels();
  kernels->set_field_segments(seg);
  kernels->add_field_at_particles(p, out, gradient, nullptr);  // warm-up
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    kernels->add_field_at_particles(p, out, gradient, nullptr);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt);
    seconds += dt;
    benchmark::DoNotOptimize(u.data());
  }
  const double pairs = double(seg.size()) * double(n) * double(state.iterations());
  state.counters["segments"] = seg.size();
  state.counters["pairs_per_s"] = pairs / seconds;
  state.SetLabel("cpu, " + std::to_string(omp_get_max_threads()) + " threads");
}

BENCHMARK(BM_SegmentField)
    ->ArgsProduct({{1, 0}, {10000}})
    ->ArgNames({"gradient", "particles"})
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
