// Per-pair kernels against closed-form Biot-Savart results.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/panel_ring.hpp"
#include "common/panel_segment_field.hpp"
#include "common/units.hpp"
#include "common/vortex_segment.hpp"

namespace rw {
namespace {

TEST(VortexSegment, LongSegmentApproachesInfiniteLine) {
  // Finite segment of half-length L at distance h from its middle: u = Gamma/(2 pi h) * L /
  // sqrt(L^2 + h^2) (K&P eq. 2.72 with beta angles).
  const double L = 50.0, h = 0.3;
  const Vec3 u = segment_velocity(Vec3{0, 0, h}, Vec3{-L, 0, 0}, Vec3{L, 0, 0}, 0.0);
  const double exact = 1.0 / (2.0 * pi * h) * L / std::sqrt(L * L + h * h);
  // 1e-10: n1 n2 + r1.r2 ~ 2 h^2 is formed from terms ~L^2, losing ~eps L^2 / h^2 = 6e-12.
  EXPECT_NEAR(u.y / -exact, 1.0, 1e-10);  // right-hand rule: +x vortex, point above: -y
  EXPECT_NEAR(u.x, 0.0, 1e-15);
  EXPECT_NEAR(u.z, 0.0, 1e-15);
}

TEST(VortexSegment, ArbitraryPointsMatchAngleFormula) {
  // u = Gamma/(4 pi d) (cos b1 - cos b2) e_phi (K&P eq. 2.69), on random points; 1e-12 relative.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Vec3 a{d(rng), d(rng), d(rng)}, b{d(rng), d(rng), d(rng)}, p{d(rng), d(rng), d(rng)};
    const Vec3 u = segment_velocity(p, a, b, 0.0);
    const Vec3 e = (b - a) / norm(b - a);
    const Vec3 foot = a + e * dot(p - a, e);
    const double dist = norm(p - foot);
    const double c1 = dot(e, p - a) / norm(p - a), c2 = dot(e, p - b) / norm(p - b);
    const double mag = (c1 - c2) / (4.0 * pi * dist);
    const Vec3 ephi = cross(e, p - foot) / dist;
    EXPECT_NEAR(norm(u - ephi * mag) / std::abs(mag), 0.0, 1e-10);
  }
}

TEST(VortexSegment, SquareRingCentreVelocity) {
  // Centre of a square ring of side s: |u| = 2 sqrt(2) Gamma / (pi s), along the ring's normal
  // by the right-hand rule (four segments, each Gamma sqrt2 / (pi s) ... summed), 1e-12.
  const double s = 0.7;
  const Vec3 c0{0, 0, 0}, c1{s, 0, 0}, c2{s, s, 0}, c3{0, s, 0};
  const Vec3 u = ring_velocity(Vec3{s / 2, s / 2, 0}, c0, c1, c2, c3, 0.0);
  EXPECT_NEAR(u.z / (2.0 * std::sqrt(2.0) / (pi * s)), 1.0, 1e-12);
}

TEST(VortexSegment, CoreBoundsVelocityLikeAnAlgebraicVortex) {
  // With a core radius rc the velocity near the middle of a long segment follows
  // Gamma h / (2 pi (h^2 + rc^2)) (Scully-type core), bounded by Gamma / (4 pi rc) at h = rc and
  // zero on the axis; far away it equals the singular law to O(rc^2/h^2). Tolerance 1e-3 from the
  // finite length (L / h = 1e3) and the O(h^2/L^2) terms of the expansion.
  const double L = 100.0, rc = 0.05;
  for (double h : {0.0, 0.01, 0.05, 0.2}) {
    const Vec3 u = segment_velocity_core(Vec3{0, 0, h}, Vec3{-L, 0, 0}, Vec3{L, 0, 0}, rc);
    const double expected = h / (2.0 * pi * (h * h + rc * rc));
    EXPECT_NEAR(-u.y, expected, 1e-3 * (1.0 / (4.0 * pi * rc))) << "h " << h;
  }
  const Vec3 far = segment_velocity_core(Vec3{0, 0, 5.0}, Vec3{-1, 0, 0}, Vec3{1, 0, 0}, rc);
  const Vec3 sing = segment_velocity(Vec3{0, 0, 5.0}, Vec3{-1, 0, 0}, Vec3{1, 0, 0}, 0.0);
  EXPECT_NEAR(far.y / sing.y, 1.0, 2.0 * rc * rc / 25.0);
}

}  // namespace
}  // namespace rw

namespace rw {
namespace {

TEST(VortexSegment, AnalyticGradientMatchesCentralDifferences) {
  // Random segments, cores and points: the analytic gradient of the regularised segment field
  // against central differences with h = 1e-3 core (truncation ~1e-6 relative); tolerance 1e-5
  // of the gradient's largest entry.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<double> ax, ay, az, bx, by, bz, g, core;
  for (int k = 0; k < 40; ++k) {
    ax.push_back(d(rng));
    ay.push_back(d(rng));
    az.push_back(d(rng));
    bx.push_back(d(rng));
    by.push_back(d(rng));
    bz.push_back(d(rng));
    g.push_back(d(rng));
    core.push_back(0.05 + 0.05 * d(rng));
  }
  const SegmentArrays s{ax.data(), ay.data(), az.data(),   bx.data(), by.data(),
                        bz.data(), g.data(),  core.data(), 40};
  for (int k = 0; k < 50; ++k) {
    const Vec3 p{d(rng), d(rng), d(rng)};
    const double tc = 0.02 + 0.1 * std::abs(d(rng));
    double ga[9], gf[9];
    const Vec3 ua = segments_velocity_gradient_at(s, p, tc, ga);
    const Vec3 uf = segments_velocity_gradient_fd(s, p, tc, gf);
    double gmax = 0.0;
    for (double v : gf) gmax = std::max(gmax, std::abs(v));
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(ga[i], gf[i], 1e-5 * gmax) << "entry " << i;
    EXPECT_NEAR(norm(ua - uf), 0.0, 1e-12 * norm(uf));
  }
}

}  // namespace
}  // namespace rw
