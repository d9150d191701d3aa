// The damping of the blades' first torsion mode in hover, measured by free decay: the pitch
// damping the sections' non-circulatory moment gives it, and, with that moment off (the mode then
// near neutral, where the coupling's smaller terms decide), the convergence of what is left with
// the time step, its dip at an integer frequency ratio (Loewy's returning wake), and the
// structural damping the case adds.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "common/units.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"
#include "reduced_case.hpp"

namespace rw::coupling {
namespace {

// The reduced HART II blade pair in hover (no free stream, no shaft tilt, no cyclic, no trim)
// under the prescribed wake: after the load ramp ends the loads are steady, and what the ramp's
// end set ringing is the blades' free response.
Case hover(double step_deg, double torsion_damping, double gj_scale, UnsteadyMoment moment) {
  Case c = test::reduced_hart2_hover(2.0);
  c.rotor.unsteady_moment = moment;
  c.operating.trim.reset();
  c.schedule.prescribed_early_wake = true;
  c.schedule.wake_start_revolution = 1.9;
  c.schedule.load_ramp_revolutions = 1.0;
  c.discretisation.azimuth_step = to_rad(step_deg);
  // The second-order coupling: the staggered one adds an error of first order in the step to
  // the damping (aeroelastic_solver.hpp).
  c.discretisation.linear_load_extrapolation = true;
  c.rotor.structure->torsion_damping_ratio = torsion_damping;
  for (double& gj : c.rotor.structure->gj) gj *= gj_scale;
  return c;
}

struct Fit {
  double omega = 0.0, sigma = 0.0, residual = 0.0;
  double dt = 0.0;  // s, the record's step
  double zeta() const { return sigma / std::hypot(sigma, omega); }
};

// x(t) = a + b t + exp(-sigma t) (C cos(omega t) + S sin(omega t)): linear least squares for
// a, b, C, S at each (sigma, omega), the two searched on shrinking grids.
Fit damped_fit(const std::vector<double>& t, const std::vector<double>& x, double omega0) {
  const auto residual = [&](double sigma, double omega) {
    Eigen::MatrixXd A(t.size(), 4);
    Eigen::VectorXd y(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double e = std::exp(-sigma * t[k]);
      A.row(k) << 1.0, t[k], e * std::cos(omega * t[k]), e * std::sin(omega * t[k]);
      y(k) = x[k];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
    return (A * c - y).squaredNorm();
  };
  Fit best{omega0, 0.0, residual(0.0, omega0)};
  double dw = 0.2 * omega0, ds = 0.1 * omega0;
  for (int level = 0; level < 12; ++level, dw *= 0.3, ds *= 0.3) {
    const Fit centre = best;
    for (int i = -5; i <= 5; ++i)
      for (int j = -5; j <= 5; ++j) {
        const double w = centre.omega + 0.2 * i * dw, s = centre.sigma + 0.2 * j * ds;
        const double r = residual(s, w);
        if (r < best.residual) best = {w, s, r};
      }
  }
  return best;
}

const char* moment_name(UnsteadyMoment m) {
  return m == UnsteadyMoment::lattice      ? "lattice"
         : m == UnsteadyMoment::theodorsen ? "theodorsen"
                                           : "none";
}

Fit torsion_decay(double step_deg, double torsion_damping, double gj_scale = 1.0,
                  UnsteadyMoment moment = UnsteadyMoment::none) {
  const Case c = hover(step_deg, torsion_damping, gj_scale, moment);
  AeroelasticSolver s(c, Backend::cpu);
  const int n = static_cast<int>(c.schedule.revolutions * s.steps_per_revolution());
  const int first = s.steps_per_revolution() + s.steps_per_revolution() / 12;
  std::vector<double> t, x;
  for (int k = 0; k < n; ++k) {
    s.advance();
    if (k < first) continue;
    t.push_back(s.time() - s.steps_per_revolution() * s.dt());
    x.push_back(s.tip(0).torsion_rad);
  }
  const double omega0 = 6.0 * std::sqrt(gj_scale) * c.operating.omega;
  Fit f = damped_fit(t, x, omega0);
  f.dt = s.dt();
  std::printf(
      "[ info ] step %.1f deg, zeta_s %.2f, GJ x %.2f, unsteady moment %s: %.3f/rev, "
      "zeta %.5f\n",
      step_deg, torsion_damping, gj_scale, moment_name(moment), f.omega / c.operating.omega,
      f.zeta());
  return f;
}

// The damping ratio of the BDF2 scheme itself on an undamped mode, from the root of
// (3 - 2 i w dt) z^2 - 4 z + 1 = 0 that carries the oscillation.
double bdf2_damping(double w_dt) {
  const std::complex<double> a{3.0, -2.0 * w_dt};
  const std::complex<double> root = (2.0 + std::sqrt(4.0 - a)) / a;
  const std::complex<double> s = std::log(root);
  return -s.real() / std::abs(s);
}

// Theodorsen's non-circulatory moment about the quarter chord, -pi rho b^3 V dtheta/dt, damps a
// torsion mode by zeta = int (pi/8) rho Omega r c^3 phi^2 dr / (2 omega int I11 phi^2 dr) in strip
// theory (phi the quarter sine of a uniform cantilever in torsion), times the mode's share of
// torsion. The HART II blade is light in torsion (I11 = 6.2e-4 kg m), so the air damps it
// heavily: estimate 0.178 (share 1.00 on this 5-element beam). Measured at 2 deg steps: 0.1458
// with the moment against -0.0046 without, 0.150 added, 0.85 of the estimate. Bounds 0.75 and
// 1.05 of it: the estimate takes the structural mode shape alone, while the coupled mode also
// moves in flap, which this moment does not damp, and a mode this damped is fitted over its
// first few cycles. (The lattice's own moment, the cases' default, holds the same term; its free
// decay here is masked by the moment of the returning tip vortices, so SectionMoment.* checks it
// against Theodorsen on a prescribed pitch oscillation instead.)
TEST(CouplingTimeStep, PitchRateMomentGivesTheTorsionModeTheodorsensDamping) {
  const Case c = hover(2.0, 0.0, 1.0, UnsteadyMoment::theodorsen);
  const Fit on = torsion_decay(2.0, 0.0, 1.0, UnsteadyMoment::theodorsen),
            off = torsion_decay(2.0, 0.0);
  const SectionStructure& st = *c.rotor.structure;
  const double r0 = c.rotor.hinge_offset, R = c.rotor.radius, chord = c.rotor.stations.chord[0];
  double aero = 0.0, inertia = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double r = r0 + (k + 0.5) / 1000.0 * (R - r0);
    const double phi2 = std::pow(std::sin(0.5 * pi * (r - r0) / (R - r0)), 2);
    aero += pi / 8.0 * c.operating.density * c.operating.omega * r * std::pow(chord, 3) * phi2;
    inertia += st.i11[0] * phi2;
  }
  double share = 0.0, nearest = 1e300;  // of the beam's mode nearest the fitted frequency
  for (const auto& m : AeroelasticSolver(c, Backend::cpu).beam(0).modes(6))
    if (std::abs(m.frequency - off.omega) < nearest) {
      nearest = std::abs(m.frequency - off.omega);
      share = m.torsion_share;
    }
  const double estimate = aero / (2.0 * on.omega * inertia) * share;
  const double added = on.zeta() - off.zeta();
  std::printf("[ info ] added %.4f, strip-theory estimate %.4f (torsion share %.2f)\n", added,
              estimate, share);
  EXPECT_GT(added, 0.75 * estimate);
  EXPECT_LT(added, 1.05 * estimate);
}

// The tests below leave the unsteady moment off: they measure the smaller terms that decide a
// torsion mode near neutral.
// Without structural damping the coupled model leaves this mode (5.9/rev) at -0.66 % of critical
// once the scheme's own damping is taken off; at 2 and 1 deg that is 0.21 and 0.03 %, and what
// is left agrees between the two steps to 2e-5 (bound 1e-3, a sixth of the mode's damping; with
// the staggered coupling the two read -0.88 and -0.82 %, 6e-4 apart).
TEST(CouplingTimeStep, TorsionModeDampingConvergesWithTheStep) {
  const Fit coarse = torsion_decay(2.0, 0.0), fine = torsion_decay(1.0, 0.0);
  const double z2 = coarse.zeta() - bdf2_damping(coarse.omega * coarse.dt);
  const double z1 = fine.zeta() - bdf2_damping(fine.omega * fine.dt);
  std::printf("[ info ] without the scheme's damping: %.5f at 2 deg, %.5f at 1 deg\n", z2, z1);
  EXPECT_NEAR(z2, z1, 1e-3);
  EXPECT_NEAR(coarse.omega, fine.omega, 0.01 * fine.omega);
}

// Loewy (1957): in hover the shed wake of earlier passes lies close under the disc, and at integer
// ratios of the mode's frequency to the rotor's its layers induce in phase with the blade's
// motion, which takes the aerodynamic damping away. The HART II blade's torsion mode sits at
// 5.9/rev: with GJ scaled to put it at 5.5 or 6.3/rev the mode is damped (measured +1.25 % and
// +0.78 % against -0.46 %, at 2 deg steps); bounds half of those gaps.
TEST(CouplingTimeStep, TorsionModeLosesItsDampingAtAnIntegerFrequencyRatio) {
  const Fit at = torsion_decay(2.0, 0.0), below = torsion_decay(2.0, 0.0, 0.85),
            above = torsion_decay(2.0, 0.0, 1.15);
  EXPECT_LT(at.zeta(), 0.0);
  EXPECT_GT(below.zeta(), at.zeta() + 0.008);
  EXPECT_GT(above.zeta(), at.zeta() + 0.006);
}

// rotor.structure.torsion_damping_ratio: a dashpot on the twist rate adds at most its ratio to the
// mode (the whole mode moving in twist); the rest of this mode's motion is flap bending, so it
// adds less: measured 0.84 zeta_s at 2 % of critical.
TEST(CouplingTimeStep, TorsionDampingRatioDampsTheMode) {
  const double zs = 0.02;
  const double added = torsion_decay(2.0, zs).zeta() - torsion_decay(2.0, 0.0).zeta();
  EXPECT_GT(added, 0.7 * zs);
  EXPECT_LT(added, 1.02 * zs);
}

}  // namespace
}  // namespace rw::coupling
