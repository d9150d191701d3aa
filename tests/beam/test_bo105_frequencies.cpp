// BO105 model blade (paper's Table 2, 1050 rpm, clamped at 0.44 m): rotating frequencies with mesh
// convergence, and the non-rotating first flap and lag frequencies against the uniform
// Euler-Bernoulli cantilever (3.51602 sqrt(EI / (m L^4)), L = 1.56 m).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/beam/bo105_blade.hpp"

namespace rw::beam {
namespace {

std::vector<BeamMode> modes_at(int n, double omega, bool twisted = true) {
  BeamModel m = bo105_model(n);
  m.omega = omega;
  if (!twisted) m.twist.clear();
  BladeStructure blade(m);
  blade.steady(5);
  return blade.modes(6);
}

TEST(Bo105Blade, NonRotatingFundamentalsMatchUniformCantilever) {
  // Untwisted (the -6.2 deg pre-twist couples the stiff lag bending with the 25 times softer flap
  // bending and lowers the lag fundamental by 0.9 %). Rotary inertia (I33 / m = (25 mm)^2) lowers
  // the lag fundamental by ~6e-4; 40 elements leave an O(h^2) error ~2e-4: tolerance 2e-3.
  const auto ms = modes_at(40, 0.0, false);
  const double len4 = std::pow(1.56, 4);
  const double flap = 3.51602 * std::sqrt(190.0 / (0.948 * len4));
  const double lag = 3.51602 * std::sqrt(4710.0 / (0.948 * len4));
  EXPECT_NEAR(ms[0].frequency / flap, 1.0, 2e-3);
  EXPECT_GT(ms[0].flap_share, 0.9);
  EXPECT_NEAR(ms[1].frequency / lag, 1.0, 2e-3);
  EXPECT_GT(ms[1].lag_share, 0.9);
}

TEST(Bo105Blade, RotatingFrequenciesConverge) {
  const double om = rpm_to_rad_s(kBo105NominalRpm);
  const auto a = modes_at(10, om), b = modes_at(20, om), c = modes_at(40, om);
  // Modes 1-3 (lag 1, flap 1, flap 2); the next pair is flap 3 and torsion 1 coupled through the
  // twist near their crossing, whose order under refinement is not monotone.
  for (int k = 0; k < 3; ++k) {
    std::printf("BO105 1050 rpm mode %d: %.4f /rev (flap %.2f, lag %.2f, torsion %.2f)\n", k + 1,
                c[k].frequency / om, c[k].flap_share, c[k].lag_share, c[k].torsion_share);
    // Second order in the mesh, and the 40-element value within 2e-3 of its extrapolation.
    EXPECT_NEAR(std::log2((a[k].frequency - b[k].frequency) / (b[k].frequency - c[k].frequency)),
                2.0, 0.25)
        << "mode " << k + 1;
    EXPECT_NEAR((c[k].frequency - b[k].frequency) / 3.0 / c[k].frequency, 0.0, 2e-3);
  }
  // The first lag and flap modes of this hingeless blade lie above 1/rev (stiff in-plane,
  // 22 % root offset) and the first torsion well above them.
  EXPECT_GT(c[0].frequency / om, 1.0);
  EXPECT_GT(c[1].frequency / om, 1.0);
}

}  // namespace
}  // namespace rw::beam
