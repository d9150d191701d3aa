// Uniform rotating cantilever (benchmarks sec. 4; Hodges & Rutkowski 1981, Wright et al. 1982):
// flap modes 1-3 and lag mode 1 versus lambda = Omega sqrt(m L^4 / EI), modal analysis about the
// steady rotating state (centrifugal stiffening enters through the steady axial force).
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/beam/modal_analysis.hpp"
#include "tests/beam/beam_test_helpers.hpp"

namespace rw::beam {
namespace {

// Frequencies (nondimensional, L = m = EI = 1) of the first `count` modes dominated by motion along
// b3 (flap) or b2 (lag). The other bending direction is made 100 times stiffer so the families
// separate; EA, GA, GJ are 1e6 (practically inextensible, as the Euler-Bernoulli table assumes).
std::vector<double> rotating_frequencies(int n, double lambda, bool lag, int count) {
  SectionProperties s = testing::stiff_section(1.0, 1.0, 1e6);
  (lag ? s.EI2 : s.EI3) = 100.0;
  s.mass = 1.0;
  s.I11 = 1e-6;  // torsion carries no inertia in the table's model: keep it far above the range
  BeamSystem sys = testing::cantilever(s, 1.0, n);
  sys.set_frame_rotation({0.0, 0.0, lambda});  // shaft along z: flap is z (b3), lag is y (b2)
  sys.solve_steady(1);
  std::vector<double> f;
  for (const BeamMode& m : modal_analysis(sys, 12)) {
    EXPECT_LT(std::abs(m.growth), 1e-6 * m.frequency);  // conservative, gyroscopic: Re(s) = 0
    if ((lag ? m.lag_share : m.flap_share) > 0.9 && static_cast<int>(f.size()) < count)
      f.push_back(m.frequency);
  }
  return f;
}

TEST(BeamModal, UniformRotatingCantileverMatchesTable) {
  struct Row {
    double lambda, f1, f2, f3, lag1;
  };
  const Row table[] = {
      {0, 3.51602, 22.03449, 61.69721, 3.51602},   {1, 3.68165, 22.18101, 61.84176, 3.54324},
      {2, 4.13732, 22.61492, 62.27318, 3.62180},   {4, 5.58500, 24.27335, 63.96676, 3.89772},
      {6, 7.36037, 26.80908, 66.68391, 4.26323},   {8, 9.25684, 29.99538, 70.29296, 4.65715},
      {10, 11.20233, 33.64037, 74.64929, 5.04897}, {12, 13.17015, 37.60311, 79.61448, 5.4270}};
  for (const Row& row : table) {
    // Meshes of 20 and 40 elements, Richardson-extrapolated with the observed second order.
    // Tolerances (relative): 1e-4 for the first flap and lag modes, 2e-4 for flap 2 and 5e-4 for
    // flap 3, whose O(h^4) remainder after extrapolation is larger (k3 L = 7.9: (k h)^4 ~ 1e-3
    // times a small constant); the table has 6 digits (5e-6 relative rounding).
    const auto f20 = rotating_frequencies(20, row.lambda, false, 3);
    const auto f40 = rotating_frequencies(40, row.lambda, false, 3);
    const auto l20 = rotating_frequencies(20, row.lambda, true, 1);
    const auto l40 = rotating_frequencies(40, row.lambda, true, 1);
    ASSERT_EQ(f40.size(), 3u);
    ASSERT_EQ(l40.size(), 1u);
    auto rich = [](double coarse, double fine) { return (4.0 * fine - coarse) / 3.0; };
    const double want[] = {row.f1, row.f2, row.f3};
    const double tol[] = {1e-4, 2e-4, 5e-4};
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(rich(f20[k], f40[k]) / want[k], 1.0, tol[k])
          << "flap " << k + 1 << " lambda " << row.lambda;
    // Lag: the table ignores Coriolis coupling with axial motion (w_lag^2 = w_flap^2 - lambda^2);
    // with EA = 1e6 EI / L^2 that coupling changes the frequency by ~lambda^2 EI / (EA L^2) < 2e-4.
    EXPECT_NEAR(rich(l20[0], l40[0]) / row.lag1, 1.0, 3e-4) << "lag lambda " << row.lambda;
  }
}

TEST(BeamModal, FrequencyConvergesAtSecondOrder) {
  // Third flap mode at lambda = 12 on 10, 20, 40 elements: observed order within 0.2 of 2.
  const auto a = rotating_frequencies(10, 12.0, false, 3),
             b = rotating_frequencies(20, 12.0, false, 3),
             c = rotating_frequencies(40, 12.0, false, 3);
  EXPECT_NEAR(testing::observed_order(a[2], b[2], c[2]), 2.0, 0.2);
  EXPECT_NEAR(testing::observed_order(a[0], b[0], c[0]), 2.0, 0.2);
}

}  // namespace
}  // namespace rw::beam
