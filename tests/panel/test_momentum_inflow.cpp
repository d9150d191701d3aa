// Glauert's uniform inflow and Drees' linear one against their closed-form limits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cpu/panel/momentum_inflow.hpp"

namespace rw::panel {
namespace {

const Vec3 kUp{0.0, 0.0, 1.0};

TEST(MomentumInflow, HoverIsSimpleMomentumTheory) {
  // v_i = sqrt(T / (2 rho A)) exactly; the bisection stops at 1e-12 relative.
  const Vec3 w = glauert_inflow(3300.0, 1.2, 12.0, Vec3{}, kUp);
  EXPECT_NEAR(w.z, -std::sqrt(3300.0 / (2.0 * 1.2 * 12.0)), 1e-10);
  EXPECT_EQ(w.x, 0.0);
}

TEST(MomentumInflow, EdgewiseFlightSolvesGlauertsBalance) {
  // Edgewise at 33 m/s: T = 2 rho A v |V - v n| to 1e-10 relative, and within 0.5 % of the
  // high-speed limit T / (2 rho A V) (the correction is (v/V)^2 / 2 ~ 5e-3).
  const double T = 3300.0, rho = 1.2055, A = 12.566, V = 33.0;
  const Vec3 w = glauert_inflow(T, rho, A, Vec3{V, 0.0, 0.0}, kUp);
  const double v = -w.z;
  EXPECT_NEAR(2.0 * rho * A * v * std::hypot(V, v), T, 1e-10 * T);
  EXPECT_NEAR(v, T / (2.0 * rho * A * V), 5e-3 * v);
}

TEST(MomentumInflow, DescentAndClimbChangeTheInflowTheRightWay) {
  // At the same thrust a climbing disc (flow from above, V.n < 0) draws less inflow than one in
  // hover, and one in slow axial descent (1 m/s from below) more: v (v - 1) = T / (2 rho A).
  const double h = -glauert_inflow(1000.0, 1.2, 10.0, Vec3{}, kUp).z;
  EXPECT_LT(-glauert_inflow(1000.0, 1.2, 10.0, Vec3{0.0, 0.0, -5.0}, kUp).z, h);
  const double d = -glauert_inflow(1000.0, 1.2, 10.0, Vec3{0.0, 0.0, 1.0}, kUp).z;
  EXPECT_NEAR(d * (d - 1.0), 1000.0 / 24.0, 1e-9);
  EXPECT_EQ(norm(glauert_inflow(-5.0, 1.2, 10.0, Vec3{}, kUp)), 0.0);
}

// Drees' coefficients against the fit written out with cos and sin (to 1e-12): in hover the
// distribution is uniform, edgewise at mu = 0.15 the skew angle is 84 deg and kx near
// 4/3 (1 - 1.8 mu^2), and a disc in slow descent whose free stream blows more up through it than
// the inflow takes down is held at the 90-deg value.
TEST(MomentumInflow, DreesCoefficientsFollowTheWakeSkewAngle) {
  const double T = 3300.0, rho = 1.2055, A = 12.566, tip = 218.0;
  const LinearInflow h = drees_inflow(T, rho, A, Vec3{}, kUp, tip);
  EXPECT_NEAR(h.v0_m_s, std::sqrt(T / (2.0 * rho * A)), 1e-10);
  EXPECT_NEAR(h.kx, 0.0, 1e-12);
  EXPECT_EQ(h.ky, 0.0);

  const double V = 0.15 * tip;
  const LinearInflow e = drees_inflow(T, rho, A, Vec3{V, 0.0, 0.0}, kUp, tip);
  const double mu = 0.15, lambda = e.v0_m_s / tip, chi = std::atan(mu / lambda);
  EXPECT_NEAR(e.v0_m_s, -glauert_inflow(T, rho, A, Vec3{V, 0.0, 0.0}, kUp).z, 1e-12);
  EXPECT_NEAR(e.kx, 4.0 / 3.0 * (1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi), 1e-12);
  EXPECT_NEAR(e.ky, -0.3, 1e-12);
  EXPECT_NEAR(chi, 84.2 * std::numbers::pi / 180.0, 0.1 * std::numbers::pi / 180.0);

  // 6 deg of shaft tilt back: 3.4 m/s up through the disc against an inflow of about 3.3 m/s.
  const double a = 6.0 * std::numbers::pi / 180.0;
  const LinearInflow d =
      drees_inflow(T, rho, A, Vec3{V * std::cos(a), 0.0, V * std::sin(a)}, kUp, tip);
  const double mu_d = mu * std::cos(a);
  ASSERT_LT(d.v0_m_s, V * std::sin(a));
  EXPECT_NEAR(d.kx, 4.0 / 3.0 * (1.0 - 1.8 * mu_d * mu_d), 1e-12);
  EXPECT_NEAR(d.ky, -2.0 * mu_d, 1e-12);
}

// In the hub frame (x downstream, y = sense r sin psi) Drees' inflow is largest at the back of the
// disc and, kx > 0 and ky < 0, smaller on the advancing side: +y counter-clockwise, -y clockwise.
// Beyond the square of side 2R it keeps the edge's value. 1e-6 m/s: the values, made in double,
// are rounded once to FP32 (half an ulp of 7 m/s is 2.4e-7).
TEST(MomentumInflow, DreesInflowInTheHubFrame) {
  const LinearInflow d{3.0, 1.2, -0.3};
  const double R = 2.0;
  for (int sense : {1, -1}) {
    auto field = particles::make_cpu_linear_field(hub_frame_inflow(d, R, sense));
    const float px[] = {2.0f, -2.0f, 0.0f, 0.0f, 5.0f, 1.0f};
    const float py[] = {0.0f, 0.0f, 2.0f, -2.0f, 0.0f, 0.0f};
    const float pz[] = {0.0f, 0.0f, 0.0f, 0.0f, -1.0f, -3.0f};
    particles::ParticleArraysView p;
    p.x = px;
    p.y = py;
    p.z = pz;
    p.count = 6;
    std::vector<float> u(6, 0.0f), v(6, 0.0f), w(6, 0.0f);
    particles::MutableVelocityView out;
    out.u = u.data();
    out.v = v.data();
    out.w = w.data();
    field->add_velocity(p, out, false, 0.0, nullptr);
    EXPECT_NEAR(w[0], -3.0 * 2.2, 1e-6);                  // back
    EXPECT_NEAR(w[1], -3.0 * -0.2, 1e-6);                 // front: upwash
    EXPECT_NEAR(w[sense > 0 ? 2 : 3], -3.0 * 0.7, 1e-6);  // advancing side
    EXPECT_NEAR(w[sense > 0 ? 3 : 2], -3.0 * 1.3, 1e-6);  // retreating side
    EXPECT_NEAR(w[4], w[0], 1e-6);                        // held past the edge, at any height
    EXPECT_NEAR(w[5], -3.0 * 1.6, 1e-6);
    EXPECT_EQ(u[0], 0.0f);
    EXPECT_EQ(v[2], 0.0f);
  }
}

}  // namespace
}  // namespace rw::panel
