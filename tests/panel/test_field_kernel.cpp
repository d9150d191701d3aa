// The OpenMP segment-field kernels (vectorised sums over segments) against the plain per-pair
// loop over segment_velocity_gradient_core: the same field to round-off, the sums only change
// order. Includes the points where a pair gives zero (a segment's end points; its line without a
// core), which the vectorised loop handles by selects instead of early returns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/particle_types.hpp"
#include "common/vortex_segment.hpp"
#include "cpu/panel/panel_kernels.hpp"
#include "cpu/panel/segment_sums.hpp"

namespace rw::panel {
namespace {

// Velocity and gradient (r[0..2], r[3 + 3 i + j]) by the plain loop over pairs.
void reference_sums(const SegmentArrays& s, const Vec3& p, double target_core, double* r) {
  double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  Vec3 u{};
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{s.ax[k], s.ay[k], s.az[k]}, b{s.bx[k], s.by[k], s.bz[k]};
    const double core = std::max(s.core[k], target_core);
    u += segment_velocity_gradient_core(p, a, b, core, s.gamma[k], g);
  }
  r[0] = u.x;
  r[1] = u.y;
  r[2] = u.z;
  for (int k = 0; k < 9; ++k) r[3 + k] = g[k];
}

// Positions are drawn and kept in float, so that particles (float) can sit exactly on segment
// ends: rounding double -> float -> double in one expression is not used, since GCC 12's SLP
// vectoriser at -O2 drops such a round trip on pairs of components.
Vec3f to_float(const Vec3& v) { return Vec3f{float(v.x), float(v.y), float(v.z)}; }

struct Cloud {
  SegmentSet segments;
  std::vector<Vec3f> points;
  std::vector<double> cores;
};

// 203 random segments (not a multiple of any vector width) with end points representable in
// float, cores 0 to 0.05 (a few exactly 0), plus an axis-aligned core-free segment with dyadic
// ends; 300 random points with cores 0 to 0.03, plus points exactly on segment ends, exactly on
// the dyadic segment's interior (D = 0 exactly) and extension, and near the lines of cored
// segments.
Cloud make_cloud() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0), u01(0.0, 1.0);
  std::uniform_real_distribution<float> f(-1.0f, 1.0f);
  Cloud c;
  for (int k = 0; k < 203; ++k) {
    const Vec3f a{f(rng), f(rng), 0.3f * f(rng)};
    const Vec3f b = a + Vec3f{0.2f * f(rng), 0.2f * f(rng), 0.05f * f(rng)};
    c.segments.add(Vec3(a), Vec3(b), d(rng), k % 17 == 0 ? 0.0 : 0.05 * u01(rng));
  }
  const Vec3 da{0.25, 0.5, -0.125}, db{0.75, 0.5, -0.125};
  c.segments.add(da, db, 0.7, 0.0);
  for (int k = 0; k < 300; ++k) {
    c.points.push_back(Vec3f{1.1f * f(rng), 1.1f * f(rng), 0.4f * f(rng)});
    c.cores.push_back(k % 10 == 0 ? 0.0 : 0.03 * u01(rng));
  }
  const SegmentArrays s = c.segments.view();
  for (int k = 0; k < 40; k += 4) {
    const Vec3 a{s.ax[k], s.ay[k], s.az[k]}, b{s.bx[k], s.by[k], s.bz[k]};
    c.points.push_back(to_float(a));
    c.cores.push_back(0.01);
    c.points.push_back(to_float(b));
    c.cores.push_back(0.0);
    c.points.push_back(to_float(a + (b - a) * 0.375));  // on the line up to float rounding
    c.cores.push_back(0.02);
  }
  for (const Vec3& p :
       {Vec3{0.5, 0.5, -0.125}, Vec3{0.375, 0.5, -0.125}, Vec3{1.0, 0.5, -0.125}, da, db}) {
    c.points.push_back(to_float(p));
    c.cores.push_back(0.0);
  }
  return c;
}

TEST(FieldKernel, PairGivesExactZeroAtEndsAndOnCoreFreeLine) {
  const Vec3 a{0.25, 0.5, -0.125}, b{0.75, 0.5, -0.125};
  for (const Vec3& p : {a, b, Vec3{0.5, 0.5, -0.125}}) {
    double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    const double core = (p.x == 0.5) ? 0.0 : 0.05;
    const Vec3 u = segment_velocity_gradient_core(p, a, b, core, 1.0, g);
    EXPECT_EQ(u.x, 0.0);
    EXPECT_EQ(u.y, 0.0);
    EXPECT_EQ(u.z, 0.0);
    for (double v : g) EXPECT_EQ(v, 0.0);
    const Vec3 v = segment_velocity_core(p, a, b, core);
    EXPECT_EQ(norm(v), 0.0);
  }
}

// The per-target sums in double, velocity only and with gradient, to 1e-12 of the largest value
// at each point.
TEST(FieldKernel, VectorisedSumsMatchPlainLoop) {
  const Cloud c = make_cloud();
  const SegmentArrays s = c.segments.view();
  // The end-point targets are the segments' ends exactly.
  ASSERT_EQ(Vec3(c.points[300]).x, s.ax[0]);
  ASSERT_EQ(Vec3(c.points[301]).y, s.by[0]);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    double ref[12], got[12], vel[12];
    const Vec3 x(c.points[i]);
    reference_sums(s, x, c.cores[i], ref);
    cpu::segment_sums(s, x, c.cores[i], true, got);
    cpu::segment_sums(s, x, c.cores[i], false, vel);
    double scale = 0.0;
    for (double v : ref) scale = std::max(scale, std::abs(v));
    ASSERT_GT(scale, 0.0);
    for (int k = 0; k < 12; ++k) {
      ASSERT_TRUE(std::isfinite(got[k])) << i << " " << k;
      EXPECT_NEAR(got[k], ref[k], 1e-12 * scale) << "point " << i << " entry " << k;
    }
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(vel[k], ref[k], 1e-12 * scale) << i << " " << k;
  }
}

// Through the kernel interface: add_field_at_particles adds the sums rounded to float (the
// particle engine's precision), with and without gradient; segment_velocity returns them in
// double for core-free targets.
TEST(FieldKernel, AddFieldAtParticlesMatchesPlainLoop) {
  const Cloud c = make_cloud();
  const SegmentArrays s = c.segments.view();
  const std::size_t n = c.points.size();
  std::vector<float> x(n), y(n), z(n), sigma(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = c.points[i].x;
    y[i] = c.points[i].y;
    z[i] = c.points[i].z;
    sigma[i] = float(c.cores[i]);
  }
  particles::ParticleArraysView p;
  p.x = x.data();
  p.y = y.data();
  p.z = z.data();
  p.sigma = sigma.data();
  p.count = n;
  auto kernels = make_cpu_panel_kernels();
  kernels->set_field_segments(c.segments);
  for (bool gradient : {true, false}) {
    std::vector<std::vector<float>> o(12, std::vector<float>(n, 0.0f));
    particles::MutableVelocityView out;
    out.u = o[0].data();
    out.v = o[1].data();
    out.w = o[2].data();
    for (int k = 0; k < 9; ++k) out.grad[k] = o[3 + k].data();
    out.count = n;
    kernels->add_field_at_particles(p, out, gradient, nullptr);
    for (std::size_t i = 0; i < n; ++i) {
      double ref[12];
      // The float core is what the kernel sees.
      reference_sums(s, Vec3(c.points[i]), double(sigma[i]), ref);
      double scale = 0.0;
      for (double v : ref) scale = std::max(scale, std::abs(v));
      for (int k = 0; k < 12; ++k) {
        if (gradient || k < 3) {
          EXPECT_NEAR(o[k][i], ref[k], 1.2e-7 * std::abs(ref[k]) + 1e-12 * scale)
              << "gradient " << gradient << " point " << i << " entry " << k;
        } else {
          EXPECT_EQ(o[k][i], 0.0f);
        }
      }
    }
  }
  std::vector<Vec3> pts, u(n);
  for (const Vec3f& q : c.points) pts.emplace_back(q);
  kernels->segment_velocity(c.segments, pts, u);
  for (std::size_t i = 0; i < n; ++i) {
    double ref[12];
    reference_sums(s, pts[i], 0.0, ref);
    double scale = 0.0;
    for (double v : ref) scale = std::max(scale, std::abs(v));
    EXPECT_NEAR(norm(u[i] - Vec3{ref[0], ref[1], ref[2]}), 0.0, 1e-12 * scale) << i;
  }
}

}  // namespace
}  // namespace rw::panel
