// Static nonlinear benchmarks (validation-data/beam_benchmarks.md, sections 1-3): tip moment
// roll-up to a full circle, tip dead and follower forces against the elastica tables, the
// Bathe-Bolourchi curved cantilever; each with the observed order of mesh convergence.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "cpu/beam/wiener_milenkovic.hpp"
#include "tests/beam/beam_test_helpers.hpp"

namespace rw::beam {
namespace {

using testing::cantilever;
using testing::observed_order;
using testing::stiff_section;

struct TipState {
  V3<double> u;
  double angle;  // rotation angle [rad] in [0, 2 pi)
};

// Roll-up: L = 12, EI = 30e6/12, dead tip moment lambda pi EI / L about e3, raised in steps of
// 0.1 (continuation from the previous solution); returns the tip at the requested lambdas.
std::vector<TipState> roll_up(int n, const std::vector<double>& lambdas) {
  const double len = 12.0, ei = 30e6 / 12.0;
  SectionProperties s = stiff_section(ei, len, 1e6);
  s.EA = 30e6;  // the 1 x 1 section of the benchmark
  BeamSystem sys = cantilever(s, len, n);
  std::vector<TipState> out;
  for (int k = 1; k <= 20; ++k) {
    const double lam = 0.1 * k;
    sys.point_load(n).moment_dead = {0.0, 0.0, lam * pi * ei / len};
    sys.solve_steady(1);
    for (double want : lambdas)
      if (std::abs(want - lam) < 1e-9)
        out.push_back({sys.displacement(n), wm::angle(sys.rotation_parameters(n))});
  }
  return out;
}

TEST(BeamStatic, TipMomentRollsUpToFullCircleWithSecondOrderConvergence) {
  // Exact tip (benchmarks sec. 1). Meshes 16, 32, 64 elements. The scheme is second order: on 64
  // elements the tip error is below 2e-3 of L (observed 1.5e-4 L at lambda = 2); the tolerance is
  // set from the O(h^2) bound err(64) <= err(16) / 16 * 1.5 rather than from one observed value.
  const std::vector<double> lams{0.4, 1.0, 1.6, 2.0};
  const double ex_u1[] = {-2.918079, -12.000000, -14.270480, -12.0};
  const double ex_u2[] = {6.598402, 7.639437, 1.649600, 0.0};
  const auto c16 = roll_up(16, lams), c32 = roll_up(32, lams), c64 = roll_up(64, lams);
  for (std::size_t i = 0; i < lams.size(); ++i) {
    auto err = [&](const TipState& t) { return std::hypot(t.u[0] - ex_u1[i], t.u[1] - ex_u2[i]); };
    EXPECT_LT(err(c64[i]), 0.024) << "lambda " << lams[i];  // 2e-3 L
    EXPECT_LT(err(c64[i]), 1.5 * err(c16[i]) / 16.0) << "lambda " << lams[i];
    // Observed order of the tip error between 32 and 64 elements, within 0.15 of 2 (the 16-element
    // mesh is still pre-asymptotic at lambda = 2: order 1.83 from 16 to 32).
    EXPECT_NEAR(std::log2(err(c32[i]) / err(c64[i])), 2.0, 0.15) << "lambda " << lams[i];
  }
  // lambda 0.4: the tip rotation equals the bending angle M L / EI = 0.4 pi (1e-3 rad on 64).
  EXPECT_NEAR(c64[0].angle, 1.256637, 1e-3);
  // lambda 2: a full turn. The rotation parameters were rescaled past pi, so the tip reads the
  // identity (angle ~0 or ~2 pi) instead of a singular |c| -> infinity.
  EXPECT_LT(std::min(c64[3].angle, 2 * pi - c64[3].angle), 1e-3);
}

// Tip force P = k EI / L^2 (L = EI = 1), dead (along e3) or follower (along the tip's B3).
TipState tip_force(int n, double k, bool follower) {
  BeamSystem sys = cantilever(stiff_section(1.0, 1.0, 1e7), 1.0, n);
  if (follower)
    sys.point_load(n).force_follower = {0.0, 0.0, k};
  else
    sys.point_load(n).force_dead = {0.0, 0.0, k};
  sys.solve_steady(static_cast<int>(2 * k) + 1);
  return {sys.displacement(n), wm::angle(sys.rotation_parameters(n))};
}

void check_elastica(bool follower, const std::vector<std::array<double, 4>>& table) {
  // Richardson extrapolation of 16 and 32 elements (second order, checked below) against the
  // six-digit table. Remaining errors: extrapolation O(h^4) ~1e-5, extensibility P/EA = 1e-6, table
  // rounding 5e-7: tolerance 5e-5 (of L, or rad).
  for (const auto& row : table) {
    const TipState a = tip_force(8, row[0], follower), b = tip_force(16, row[0], follower),
                   c = tip_force(32, row[0], follower);
    auto rich = [](double coarse, double fine) { return (4.0 * fine - coarse) / 3.0; };
    EXPECT_NEAR(rich(-b.u[0], -c.u[0]), row[1], 5e-5) << "k " << row[0];
    EXPECT_NEAR(rich(b.u[2], c.u[2]), row[2], 5e-5) << "k " << row[0];
    EXPECT_NEAR(rich(b.angle, c.angle), row[3], 5e-5) << "k " << row[0];
    EXPECT_NEAR(observed_order(a.u[2], b.u[2], c.u[2]), 2.0, 0.25) << "k " << row[0];
    // The unextrapolated 32-element solution is within the O(h^2) error of 2e-3.
    EXPECT_NEAR(c.u[2], row[2], 2e-3);
  }
}

TEST(BeamStatic, TipDeadForceMatchesElastica) {
  check_elastica(false, {{0.5, 0.015919, 0.162144, 0.244534},
                         {1, 0.056433, 0.301721, 0.461352},
                         {2, 0.160642, 0.493457, 0.781750},
                         {3, 0.254420, 0.603253, 0.986017},
                         {4, 0.328941, 0.669964, 1.121239},
                         {5, 0.387628, 0.713792, 1.215368},
                         {6, 0.434589, 0.744571, 1.283697},
                         {8, 0.504828, 0.784982, 1.374432},
                         {10, 0.554996, 0.810609, 1.430286},
                         {16, 0.646773, 0.852747, 1.510072}});
}

TEST(BeamStatic, TipFollowerForceMatchesElastica) {
  check_elastica(true, {{1, 0.064354, 0.320642, 0.495885},
                        {2, 0.232638, 0.573839, 0.968239},
                        {4, 0.657254, 0.786168, 1.776436},
                        {6, 0.950498, 0.740274, 2.365547},
                        {10, 1.092123, 0.546983, 2.992715}});
}

V3<double> bathe_bolourchi(int n) {
  // 45 deg arc of radius 100 in, 1 x 1 in section, E = 1e7 psi, G = E/2, J = I2 + I3, no shear
  // correction; clamped at the root (along +x), curving towards -y; 600 lb along +z at the tip.
  SectionProperties s;
  s.EA = 1e7;
  s.GA2 = s.GA3 = 5e6;
  s.GJ = 5e6 / 6.0;
  s.EI2 = s.EI3 = 1e7 / 12.0;
  const double radius = 100.0;
  CurveDescription c;
  c.position = [radius](double t) {
    return V3<double>{radius * std::sin(t / radius), -radius * (1 - std::cos(t / radius)), 0.0};
  };
  c.frame = [radius](double t) { return rotation_z(-t / radius); };
  c.section = [s](double) { return s; };
  BeamSystem sys(build_mesh(c, uniform_arc(radius * pi / 4, n)));
  sys.clamp(0);
  sys.point_load(n).force_dead = {0.0, 0.0, 600.0};
  sys.solve_steady(6);
  return sys.displacement(n);
}

TEST(BeamStatic, BatheBolourchiCurvedCantilever) {
  const V3<double> a = bathe_bolourchi(8), b = bathe_bolourchi(16), c = bathe_bolourchi(32);
  V3<double> rich;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(observed_order(a[k], b[k], c[k]), 2.0, 0.1) << "component " << k;
    rich[k] = (4.0 * c[k] - b[k]) / 3.0;
  }
  // Published (Bathe & Bolourchi 1979, 8 three-node elements, 3 digits): within 0.25 in (0.4 % of
  // the 60 in tip displacement: their mesh and rounding).
  EXPECT_NEAR(rich[0], -23.5, 0.25);
  EXPECT_NEAR(rich[1], 13.4, 0.25);
  EXPECT_NEAR(rich[2], 53.4, 0.25);
  // Converged spectral solution: within 0.5 % of |u_tip| = 60.15 in, i.e. 0.3 in. Our limit
  // (-23.5602, 13.6045, 53.4749) agrees to 1e-6 with an independent shooting solution of the
  // continuum equations for the stated properties (bathe_bolourchi_shooting.py, run by hand); the
  // 0.3 % gap to the spectral codes is in the reference's modelling, not in the discretisation.
  const double shooting[] = {-23.5602, 13.6045, 53.4749};  // bathe_bolourchi_shooting.py, 4 digits
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rich[k], shooting[k], 1e-3) << "component " << k;
  const double ref[] = {-23.6459716, 13.7208006, 53.5776451};
  double gap = 0.0;
  for (int k = 0; k < 3; ++k) gap += (rich[k] - ref[k]) * (rich[k] - ref[k]);
  EXPECT_LT(std::sqrt(gap), 0.3);
}

}  // namespace
}  // namespace rw::beam
