// The tree code against the all-pairs pass it replaces, side by side in one benchmark: for each N
// and opening angle, one timed all-pairs pass (velocity + transposed stretching, W&L kernel) and
// the tree's passes, on a rotor-like wake. Counters: the tree's speed-up over the all-pairs pass
// measured here, its relative RMS errors against it (velocity, stretching), and the work per
// target (pairs summed directly, cluster expansions evaluated).
// With RW_BENCH_WAKE_VTP naming a wake snapshot a run wrote (outputs.vtk_every_steps, e.g.
// RUN/vtk/wake_001534.vtp), BM_CpuTreeOnSnapshot/theta does the same on that wake.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "cpu/particles/pair_interactions.hpp"
#include "cpu/particles/particle_tree.hpp"
#include "tests/io/vtp_parser.hpp"

namespace rw::particles::perf {
namespace {

// A skewed helical wake of 4 blades, radius 2 m, advance ratio 0.15, inflow ratio 0.01: 30
// trailing lines per blade (cosine-spaced towards root and tip, their strengths the spanwise
// change of an elliptic-like loading), one particle per line every 4 deg of age, cores 2.5 times
// the line spacing; the count grows with the wake's length in revolutions.
ParticleArrays rotor_wake(std::size_t n) {
  constexpr int blades = 4, lines = 30;
  constexpr double R = 2.0, mu = 0.15, lambda = 0.01, step = 4.0 * std::numbers::pi / 180.0;
  std::vector<double> r(lines + 1), gamma(lines + 1);
  for (int j = 0; j <= lines; ++j) {
    r[j] = R * (0.22 + 0.78 * 0.5 * (1.0 - std::cos(std::numbers::pi * j / lines)));
    const double s = (r[j] / R - 0.22) / 0.78;
    gamma[j] = 4.0 * std::sqrt(std::max(0.0, s * (1.0 - s)));
  }
  std::mt19937 rng(2);
  std::normal_distribution<double> jitter(0.0, 0.01);
  ParticleArrays a;
  a.reserve(n);
  for (std::size_t age = 0; a.size() < n; ++age)
    for (int b = 0; b < blades && a.size() < n; ++b)
      for (int j = 0; j <= lines && a.size() < n; ++j) {
        const double t = double(age) * step, psi = 2.0 * std::numbers::pi * b / blades - t;
        const double spacing = j == 0 ? r[1] - r[0] : r[j] - r[j - 1];
        const double strength = (j == 0 ? gamma[0] : gamma[j] - gamma[j - 1]) * R * step;
        const Vec3 x{r[j] * std::cos(psi) + mu * R * t + jitter(rng),
                     r[j] * std::sin(psi) + jitter(rng), -lambda * R * t + jitter(rng)};
        const Vec3 tangent{-std::sin(psi), std::cos(psi), 0.0};
        a.push_back(x, -strength * tangent, 2.5 * spacing, b, 0.0);
      }
  return a;
}

struct Pass {
  std::vector<float> f[6];
  explicit Pass(std::size_t n) {
    for (auto& v : f) v.assign(n, 0.0f);
  }
  cpu::PairOutputs out() {
    return {f[0].data(), f[1].data(), f[2].data(), f[3].data(), f[4].data(), f[5].data()};
  }
};

double rms_difference(const Pass& a, const Pass& b, int first) {
  double d = 0.0, s = 0.0;
  for (int k = first; k < first + 3; ++k)
    for (std::size_t i = 0; i < a.f[k].size(); ++i) {
      d += std::pow(double(a.f[k][i]) - double(b.f[k][i]), 2);
      s += std::pow(double(b.f[k][i]), 2);
    }
  return std::sqrt(d / s);
}

// The particles of a wake snapshot (vorticity, core_size, Points).
ParticleArrays snapshot(const std::string& path) {
  const test::ParsedVtp v = test::parse_vtp(path);
  const auto& x = v.array("Points", "Points").reals;
  const auto& al = v.array("PointData", "vorticity").reals;
  const auto& sg = v.array("PointData", "core_size").reals;
  ParticleArrays a;
  for (std::size_t i = 0; i < sg.size(); ++i)
    a.push_back({x[3 * i], x[3 * i + 1], x[3 * i + 2]}, {al[3 * i], al[3 * i + 1], al[3 * i + 2]},
                sg[i], 0, 0.0);
  return a;
}

void tree_versus_pairs(benchmark::State& state, const ParticleArrays& a, double theta) {
  const std::size_t n = a.size();
  const cpu::SourceArrays s{a.x.data(),       a.y.data(),       a.z.data(),     a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), a.sigma.data(), n};
  const cpu::TargetArrays t{a.x.data(),       a.y.data(),       a.z.data(), a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), n};
  const auto mode = cpu::PairMode::transposed;
  constexpr auto kernel = Kernel::winckelmans_leonard;
  Pass direct(n);
  auto t0 = std::chrono::steady_clock::now();
  cpu::pair_interactions(kernel, mode, s, t, direct.out());
  const double direct_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double tree_s = 0.0;
  cpu::TreeCounts counts;
  Pass tree(n);
  for (auto _ : state) {
    tree = Pass(n);
    t0 = std::chrono::steady_clock::now();
    counts = cpu::tree_interactions(kernel, mode, s, t, tree.out(), {theta, 64});
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(dt);
    tree_s += dt;
  }
  tree_s /= double(state.iterations());
  state.counters["direct_s"] = direct_s;
  state.counters["speed_up"] = direct_s / tree_s;
  state.counters["rms_err_velocity"] = rms_difference(tree, direct, 0);
  state.counters["rms_err_stretching"] = rms_difference(tree, direct, 3);
  state.counters["near_pairs_per_target"] = counts.near_pairs / double(n);
  state.counters["far_per_target"] = counts.far_evaluations / double(n);
}

void BM_CpuTreeVersusPairs(benchmark::State& state) {
  tree_versus_pairs(state, rotor_wake(std::size_t(state.range(0))), double(state.range(1)) / 100.0);
}
BENCHMARK(BM_CpuTreeVersusPairs)
    ->ArgsProduct({{1 << 14, 1 << 15, 1 << 16, 1 << 17}, {25, 35, 50}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

const bool registered_snapshot = [] {
  const char* path = std::getenv("RW_BENCH_WAKE_VTP");
  if (path == nullptr) return false;
  static const ParticleArrays wake = snapshot(path);
  for (const int theta : {25, 35, 50})
    benchmark::RegisterBenchmark(
        "BM_CpuTreeOnSnapshot",
        [theta](benchmark::State& s) { tree_versus_pairs(s, wake, theta / 100.0); })
        ->Arg(theta)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace rw::particles::perf
