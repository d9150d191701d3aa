// Bookkeeping of the panel loads near the free edges (root, tip): the lattice's Kutta-Joukowski
// force is conserved when it is shared out over the panels and strips, and the section loads are
// those of annular sections, which the blade's own rotational cross flow does not cross. A rigid
// Caradonna-Tung blade at 8 deg pitch, turning at 1250 rpm, carries a prescribed ring strength
// (elliptic along the span, growing towards the trailing edge like a flat plate's).
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "cpu/panel/blade_geometry.hpp"
#include "cpu/panel/section_loads.hpp"
#include "cpu/panel/surface_panels.hpp"
#include "tests/panel/caradonna_tung_case.hpp"

namespace rw::panel {
namespace {

constexpr double kRho = 1.225;

Case caradonna_tung_blade(double precone_deg) {
  Case k = testing::caradonna_tung(8.0, 4, 10, 10.0, 1.0);
  k.rotor.precone = to_rad(precone_deg);
  return k;
}

struct Blade {
  Case k;
  BladeGeometry g;
  SurfacePanels s;
  std::vector<double> gamma, zero;
  Vec3 omega;
  explicit Blade(double pitch_rate = 0.0, double precone_deg = 0.0)
      : k(caradonna_tung_blade(precone_deg)),
        g(k.rotor, k.discretisation),
        omega{0.0, 0.0, k.operating.omega} {
    std::vector<Vec3> x, v;
    g.build(k.operating.pitch.collective, pitch_rate, {}, x, v);
    for (std::size_t n = 0; n < x.size(); ++n) v[n] += cross(omega, x[n]);
    build_surface_panels(x, v, g.chordwise_panels(), g.spanwise_panels(), g.sense(), s);
    const double r0 = k.rotor.root_cutout, R = k.rotor.radius;
    for (int j = 0; j < s.ns; ++j) {
      const double e = 2.0 * (g.strip_radius(j) - r0) / (R - r0) - 1.0;
      // Skewed towards the tip (as a rotor's), so that root and tip rings differ.
      const double span = std::sqrt(1.0 - e * e) * (1.0 + 0.5 * e);
      for (int i = 0; i < s.nc; ++i) gamma.push_back(2.0 * span * std::sqrt((i + 1.0) / s.nc));
    }
    zero.assign(gamma.size(), 0.0);
  }
  SectionConditions conditions(UnsteadyMoment moment) const {
    SectionConditions c;
    c.blade_frame_omega = omega;
    c.density = kRho;
    c.unsteady_moment = moment;
    return c;
  }
  // Relative velocity of the rotation at the collocation points, plus a uniform extra flow.
  std::vector<Vec3> relative_flow(const Vec3& extra) const {
    std::vector<Vec3> q(s.panels());
    for (int p = 0; p < s.panels(); ++p) q[p] = extra - s.body_vel[p];
    return q;
  }
  // Total normal force (N) of the pressure jumps along the blade's mean normal.
  double normal_force(const std::vector<Vec3>& q) const {
    std::vector<double> dp;
    std::vector<Vec3> m;
    pressure_jumps(s, gamma.data(), zero.data(), q.data(), kRho, dp, m);
    double f = 0.0;
    for (int p = 0; p < s.panels(); ++p) f += dp[p] * s.area[p] * s.normal[p].z;
    return f;
  }
  // Normal force per unit span (N/m) of strip j from its bound (spanwise) segments alone.
  double bound_force(const std::vector<Vec3>& q, int j) const {
    double f = 0.0;
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      const auto c = s.ring_corners(p);
      const double dg = gamma[p] - (i > 0 ? gamma[p - 1] : 0.0);
      f += kRho * dot(cross(q[p], c[1] - c[0]), s.normal[p]) * dg;
    }
    return f;
  }
};

TEST(SectionLoads, UniformCrossFlowAddsNoNetLatticeForce) {
  // rho Q_s dGamma/ds integrated over a span with Gamma = 0 at both free edges is zero: a
  // spanwise flow uniform along the span only moves lift between strips. On the lattice the
  // side segments' forces telescope to zero when every segment's force is shared out in full
  // (free edges included); dropping the outer half of the edge segments leaves
  // rho Q_s (Gamma_tip - Gamma_root) dc / 2 per chordwise row (here ~3 % of the thrust).
  // Planar blade with equal chordwise rows: the cancellation is exact up to round-off (1e-12
  // relative).
  const Blade b;
  const Vec3 es = b.s.tau_s[0];  // the blade's span (precone included)
  const double f0 = b.normal_force(b.relative_flow({}));
  const double f1 = b.normal_force(b.relative_flow(es * 20.0));
  std::printf("normal force %.6f N, with 20 m/s spanwise cross flow %.6f N\n", f0, f1);
  EXPECT_GT(f0, 100.0);
  EXPECT_NEAR(f1 / f0, 1.0, 1e-12);
}

TEST(SectionLoads, AnnularSectionsCarryTheBoundVortexForce) {
  // The rotation's relative flow -Omega x x is circumferential: it crosses the lattice's
  // straight chordwise strip boundaries (angle y / r, 0.6 rad at this root) but not an annulus.
  // The section loads are those of annuli: with no wake, each strip's normal force is that of
  // its bound segments (rho Omega r Gamma_TE in the limit), which falls towards both free edges
  // with the circulation. Straight-strip bookkeeping with half the edge segments (the earlier
  // code) gave the root strip -1.1 times its bound-vortex force, the strip next to the tip +40 %
  // and a tip strip loaded more than its neighbour. Tolerance
  // 1e-9 relative (round-off of the alpha_eff round trip). The strip sum must equal the lattice
  // total (the rotational cross flow is uniform along the span: its side forces add up to 0).
  const Blade b;
  const std::vector<Vec3> q = b.relative_flow({});
  std::vector<double> dp;
  std::vector<Vec3> m;
  pressure_jumps(b.s, b.gamma.data(), b.zero.data(), q.data(), kRho, dp, m);
  std::vector<SectionLoad> L;
  section_loads(b.s, b.g, dp, m, b.gamma.data(), b.conditions(UnsteadyMoment::none), nullptr, L);
  double total = 0.0, lattice = 0.0;
  for (int j = 0; j < b.s.ns; ++j) {
    // Normal force per unit span back from the effective angle (cn = 2 pi alpha_eff).
    const double qdyn = 0.5 * kRho * L[j].speed * L[j].speed;
    const double fn = 2.0 * pi * L[j].alpha_eff * qdyn * L[j].chord;
    const double expected = b.bound_force(q, j) / L[j].width;
    EXPECT_NEAR(fn / expected, 1.0, 1e-9) << "strip " << j;
    total += fn * L[j].width;
    for (int i = 0; i < b.s.nc; ++i) {
      const int p = j * b.s.nc + i;
      lattice += dp[p] * b.s.area[p];  // planar blade: every panel normal is the strip normal
    }
  }
  EXPECT_NEAR(total / lattice, 1.0, 1e-9);
  // The loading falls over the outer and the inner strips.
  const int n = b.s.ns;
  EXPECT_LT(L[n - 1].dL_dr, L[n - 2].dL_dr);
  EXPECT_LT(L[n - 2].dL_dr, L[n - 3].dL_dr);
  EXPECT_GT(L[0].dL_dr, 0.0);
  EXPECT_LT(L[0].dL_dr, L[1].dL_dr);
}

TEST(SectionLoads, PitchRateMomentIsTheodorsensAboutTheQuarterChord) {
  // A coned blade (5 deg) turning at 1250 rpm and pitching at 4 rad/s about its pitch axis: the
  // sections' chord lines turn at 4 rad/s relative to the blade frame, while the rotation's own
  // component along the coned span (Omega sin 5 deg = 11.4 rad/s) is no pitch motion of the
  // section and must not count. The moment about the quarter chord then gains Theodorsen's
  // non-circulatory -pi rho b^3 V dtheta/dt: cm - (pi/4) c dtheta/dt / V. Tolerances: round-off.
  for (const double rate : {0.0, 4.0}) {
    const Blade b(rate, 5.0);
    const std::vector<Vec3> q = b.relative_flow({});
    std::vector<double> dp;
    std::vector<Vec3> m;
    pressure_jumps(b.s, b.gamma.data(), b.zero.data(), q.data(), kRho, dp, m);
    std::vector<SectionLoad> with, without;
    section_loads(b.s, b.g, dp, m, b.gamma.data(), b.conditions(UnsteadyMoment::theodorsen),
                  nullptr, with);
    section_loads(b.s, b.g, dp, m, b.gamma.data(), b.conditions(UnsteadyMoment::none), nullptr,
                  without);
    for (int j = 0; j < b.s.ns; ++j) {
      EXPECT_NEAR(with[j].pitch_rate, rate, 1e-9) << "strip " << j;
      const double expected = -0.25 * pi * with[j].chord * rate / with[j].speed;
      EXPECT_NEAR(with[j].cm - without[j].cm, expected, 1e-12) << "strip " << j;
      const double qc2 = 0.5 * kRho * with[j].speed * with[j].speed * with[j].chord * with[j].chord;
      EXPECT_NEAR(with[j].dM_dr - without[j].dM_dr, qc2 * expected, 1e-9 * qc2) << "strip " << j;
      EXPECT_EQ(with[j].dL_dr, without[j].dL_dr);
    }
  }
}

}  // namespace
}  // namespace rw::panel
