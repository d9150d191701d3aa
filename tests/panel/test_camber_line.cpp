// NACA mean lines against published values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/panel/camber_line.hpp"
#include "cpu/panel/spacing.hpp"

namespace rw::panel {
namespace {

TEST(CamberLine, Naca2412ZeroLiftAngleFromThinAirfoilTheory) {
  // Thin-airfoil theory for the NACA 2412 mean line: alpha_L=0 = -2.077 deg (Anderson,
  // Fundamentals of Aerodynamics, Example 4.6). The printed value has 4 digits: tolerance 0.002
  // deg.
  EXPECT_NEAR(to_deg(CamberLine("2412").zero_lift_angle()), -2.077, 0.002);
}

TEST(CamberLine, Naca2412QuarterChordMomentFromThinAirfoilTheory) {
  // Same example: cm_c/4 = (pi/4)(A2 - A1) = -0.053, printed to 2 significant digits: tolerance
  // half a unit of the last digit.
  EXPECT_NEAR(CamberLine("2412").quarter_chord_moment(), -0.053, 0.0005);
}

TEST(CamberLine, LatticeMomentTendsToThinAirfoilTheory) {
  // The two-dimensional vortex lattice of the mean line converges on the thin-airfoil moment as
  // its cosine-spaced panels get finer; its error at the blades' 8 to 10 panels (0.002 for NACA
  // 2412) is what the section loads subtract along with the lattice's moment. Bounds: under
  // 0.0025 at 8 panels, shrinking with every doubling, under 0.0003 at 256.
  const CamberLine c("2412");
  double last = 1.0;
  for (const int n : {8, 16, 32, 64, 128, 256}) {
    const double error =
        std::abs(c.lattice_quarter_chord_moment(node_distribution(Spacing::cosine, n)) -
                 c.quarter_chord_moment());
    std::printf("[ info ] %d panels: lattice cm_c/4 error %.5f\n", n, error);
    EXPECT_LT(error, n == 8 ? 0.0025 : last);
    last = error;
  }
  EXPECT_LT(last, 0.0003);
  EXPECT_EQ(CamberLine("0012").lattice_quarter_chord_moment(node_distribution(Spacing::cosine, 8)),
            0.0);
}

TEST(CamberLine, SymmetricSectionHasNoCamber) {
  const CamberLine c("0012");
  for (double x : {0.0, 0.3, 1.0}) EXPECT_EQ(c.z(x), 0.0);
  EXPECT_EQ(c.zero_lift_angle(), 0.0);
  EXPECT_EQ(c.quarter_chord_moment(), 0.0);
}

TEST(CamberLine, Naca23012MaximumCamberAndPosition) {
  // NACA 230xx: maximum camber 1.84 % at 15 % chord (Abbott & von Doenhoff, sec. 6.5 and the
  // mean-line data of App. II; the designation's "3" means max camber at 30/2 = 15 %). Values are
  // printed to 3 digits: tolerance 0.00005 on z/c and one sample step on the position.
  const CamberLine c("23012");
  double zmax = 0.0, xmax = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double x = k / 10000.0;
    if (c.z(x) > zmax) {
      zmax = c.z(x);
      xmax = x;
    }
  }
  EXPECT_NEAR(zmax, 0.0184, 0.00005);
  EXPECT_NEAR(xmax, 0.15, 0.0015);
  EXPECT_NEAR(c.z(1.0), 0.0, 1e-12);
  EXPECT_NEAR(c.z(0.0), 0.0, 1e-12);
}

TEST(CamberLine, SlopeIsTheDerivativeOfTheCamber) {
  // Central differences with step 1e-6: error ~1e-10 away from the slope kinks.
  for (const char* d : {"2412", "4415", "23012", "23112"}) {
    const CamberLine c(d);
    for (double x : {0.05, 0.11, 0.37, 0.62, 0.93}) {
      const double fd = (c.z(x + 1e-6) - c.z(x - 1e-6)) / 2e-6;
      EXPECT_NEAR(c.slope(x), fd, 1e-8) << d << " at " << x;
    }
  }
}

TEST(CamberLine, RejectsUnknownDesignations) {
  EXPECT_THROW(CamberLine("64A010"), InputError);
  EXPECT_THROW(CamberLine("2"), InputError);
}

TEST(Spacing, CosineAndTipDistributions) {
  const auto s = node_distribution(Spacing::cosine, 4);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR(s[1], 0.5 * (1.0 - std::cos(pi / 4)), 1e-15);
  const auto t = node_distribution(Spacing::tip, 4);
  EXPECT_NEAR(t[2], std::sin(pi / 4), 1e-15);
  EXPECT_EQ(t.back(), 1.0);
}

}  // namespace
}  // namespace rw::panel
