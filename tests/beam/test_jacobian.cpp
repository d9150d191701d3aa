// The analytic (forward-differentiated) Jacobian against central finite differences of the
// residual, at random states of a curved, twisted, rotating beam with offsets, follower loads and
// every rate term active.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpu/beam/beam_system.hpp"

namespace rw::beam {
namespace {

BeamSystem random_system(std::mt19937& g) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SectionProperties s;
  s.EA = 2e3;
  s.GA2 = 8e2;
  s.GA3 = 9e2;
  s.GJ = 3.0;
  s.EI2 = 5.0;
  s.EI3 = 40.0;
  s.tension_y = 0.01;
  s.tension_z = -0.004;
  s.mass = 1.3;
  s.I11 = 0.02;
  s.I22 = 0.003;
  s.I33 = 0.015;
  s.cg_y = 0.02;
  s.cg_z = 0.005;
  // Helix-like reference line with pre-twist and precone, so every frame is non-trivial.
  CurveDescription c;
  c.position = [](double t) { return V3<double>{0.3 + t, 0.1 * std::sin(t), 0.05 * t * t}; };
  c.frame = [](double t) {
    return mul_dd(rotation_y(-0.05 - 0.1 * t),
                  mul_dd(rotation_z(0.1 * std::cos(t)), rotation_x(0.3 * t)));
  };
  c.section = [s](double) { return s; };
  BeamSystem sys(build_mesh(c, uniform_arc(1.2, 4)));
  sys.clamp(0);
  sys.set_prescribed(0, 3, 0.1);  // a prescribed (pitch-like) root rotation
  sys.fix(4, 2, 0.01);            // and one prescribed tip component
  sys.set_frame_rotation({0.2, -0.3, 5.0});
  sys.set_gravity({0.5, -1.0, -9.81});
  for (int i = 0; i < 4; ++i) {
    auto& l = sys.element_load(i);
    l.force_dead = {u(g), u(g), u(g)};
    l.moment_dead = {u(g), u(g), u(g)};
    l.force_follower = {u(g), u(g), u(g)};
    l.moment_follower = {u(g), u(g), u(g)};
    l.offset = {0.0, 0.03 * u(g), 0.01 * u(g)};
  }
  sys.point_load(4).force_follower = {1.0, -2.0, 3.0};
  sys.point_load(4).moment_follower = {0.3, -0.2, 0.1};
  sys.point_load(2).force_dead = {0.0, 1.0, 0.0};
  return sys;
}

TEST(BeamJacobian, MatchesCentralDifferencesAtRandomStates) {
  std::mt19937 g(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    BeamSystem sys = random_system(g);
    const int n = sys.n_unknowns();
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = 0.5 * u(g);  // rotations up to |c| ~ 0.9 (about 50 deg)
    RateModel rates;
    rates.a0 = 1.7;
    rates.node_history.resize(6 * 5);
    rates.momentum_history.resize(6 * 4);
    for (double& h : rates.node_history) h = u(g);
    for (double& h : rates.momentum_history) h = u(g);
    Eigen::VectorXd r0, rp, rm;
    Eigen::SparseMatrix<double> jac;
    sys.jacobian(x, rates, r0, jac);
    sys.residual(x, rates, rp);
    EXPECT_LT((rp - r0).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + r0.cwiseAbs().maxCoeff()));
    const Eigen::MatrixXd ja = Eigen::MatrixXd(jac);
    // Central differences, step 1e-6: truncation ~1e-12 |f'''|, round-off ~1e-16 |f| / 1e-6, so
    // entries of order 1..2e3 agree to ~1e-6 relative; 1e-6 of the column scale is the bound.
    const double h = 1e-6;
    for (int c = 0; c < n; ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      sys.residual(xp, rates, rp);
      sys.residual(xm, rates, rm);
      const Eigen::VectorXd fd = (rp - rm) / (2 * h);
      const double col_scale = 1.0 + fd.cwiseAbs().maxCoeff();
      for (int r = 0; r < n; ++r)
        ASSERT_NEAR(ja(r, c), fd[r], 1e-6 * col_scale) << "row " << r << " col " << c;
    }
  }
}

}  // namespace
}  // namespace rw::beam
