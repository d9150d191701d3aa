// Wiener-Milenkovic parameters: rotation matrix against Rodrigues' formula, tangent operators
// against differences of the rotation matrix, chart change and recovery from a matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpu/beam/wiener_milenkovic.hpp"

namespace rw::beam {
namespace {

M3<double> rodrigues(const V3<double>& n, double phi) {
  // R = cos(phi) I + sin(phi) n~ + (1 - cos(phi)) n n^T (exact reference, independent formula).
  const double c = std::cos(phi), s = std::sin(phi);
  M3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = (1 - c) * n[i] * n[j] + (i == j ? c : 0.0);
  r[0][1] -= s * n[2];
  r[0][2] += s * n[1];
  r[1][0] += s * n[2];
  r[1][2] -= s * n[0];
  r[2][0] -= s * n[1];
  r[2][1] += s * n[0];
  return r;
}

V3<double> random_axis(std::mt19937& g) {
  std::normal_distribution<double> nd;
  V3<double> n{nd(g), nd(g), nd(g)};
  return scale(n, 1.0 / std::sqrt(dot(n, n)));
}

TEST(WienerMilenkovic, MatchesRodriguesUpToTwoPi) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> ang(0.0, 6.0);
  for (int t = 0; t < 50; ++t) {
    const V3<double> n = random_axis(g);
    const double phi = ang(g);
    const auto r = wm::rotation_matrix(wm::from_axis_angle(n, phi));
    const auto e = rodrigues(n, phi);
    // Both are exact: agreement to round-off (1e-12, the parameters reach |c| ~ 16 near 2 pi).
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(r[i][j], e[i][j], 1e-12);
    EXPECT_NEAR(wm::angle(wm::from_axis_angle(n, phi)), phi, 1e-12);
  }
}

TEST(WienerMilenkovic, OtherChartIsTheSameRotation) {
  std::mt19937 g(3);
  for (int t = 0; t < 20; ++t) {
    const V3<double> c = wm::from_axis_angle(random_axis(g), 2.0 + 0.2 * t);
    const auto r1 = wm::rotation_matrix(c), r2 = wm::rotation_matrix(wm::other_chart(c));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(r1[i][j], r2[i][j], 1e-12);
    const V3<double> back = wm::from_matrix(r1);
    const V3<double> expect = dot(c, c) <= 16.0 ? c : wm::other_chart(c);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], expect[k], 1e-10);
  }
}

TEST(WienerMilenkovic, TangentOperatorsMatchDifferencedRotation) {
  // axial(R^T dR/ds) = Qm c' and axial(dR/ds R^T) = Qs c' along a random curve c(s); central
  // differences with step 1e-5 are accurate to ~1e-10 (truncation h^2, round-off eps/h).
  std::mt19937 g(11);
  std::normal_distribution<double> nd;
  for (int t = 0; t < 20; ++t) {
    const V3<double> c{1.5 * nd(g), 1.5 * nd(g), 1.5 * nd(g)}, dc{nd(g), nd(g), nd(g)};
    const double h = 1e-5;
    const auto rp = wm::rotation_matrix(add(c, scale(dc, h)));
    const auto rm = wm::rotation_matrix(sub(c, scale(dc, h)));
    const auto r = wm::rotation_matrix(c);
    M3<double> dr;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) dr[i][j] = (rp[i][j] - rm[i][j]) / (2 * h);
    M3<double> mat{}, spa{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          mat[i][j] += r[k][i] * dr[k][j];
          spa[i][j] += dr[i][k] * r[j][k];
        }
    const V3<double> wmat{mat[2][1], mat[0][2], mat[1][0]}, wspa{spa[2][1], spa[0][2], spa[1][0]};
    const V3<double> qm = mul<double>(wm::tangent_material(c), dc);
    const V3<double> qs = mul<double>(wm::tangent_spatial(c), dc);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(wmat[k], qm[k], 1e-8);
      EXPECT_NEAR(wspa[k], qs[k], 1e-8);
    }
  }
}

}  // namespace
}  // namespace rw::beam
