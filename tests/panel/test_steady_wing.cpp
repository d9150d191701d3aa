// Flat wings in steady flow (frozen straight wake): lift slope against lifting-line and lifting-
// surface theory, spanwise loading of the elliptic wing, and convergence under panel refinement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "tests/panel/wing_cases.hpp"

namespace rw::panel {
namespace {

struct WingResult {
  double cl = 0.0;
  std::vector<double> section_cl;
};

WingResult solve_wing(const Case& c, double area) {
  SolverOptions o;
  o.initial_azimuth = pi / 2;
  RotorSolver s(c, make_cpu_panel_kernels(), nullptr, nullptr, o);
  s.solve_steady(1000.0 * c.rotor.radius);
  const RotorLoads L = s.rotor_loads();
  const double q = 0.5 * c.operating.density * c.operating.free_stream * c.operating.free_stream;
  WingResult r;
  r.cl = L.force.z / (q * area);
  for (const SectionLoad& sec : s.section_loads(0)) r.section_cl.push_back(sec.cl);
  return r;
}

TEST(SteadyWing, EllipticLiftSlopeMatchesLiftingSurfaceTheory) {
  // Helmbold's lifting-surface relation CL_alpha = 2 pi A / (2 + sqrt(A^2 + 4)) is exact for the
  // elliptic wing at both limits (A -> infinity: 2 pi; A -> 0: pi A / 2) and within ~1 % of
  // lifting-surface results in between (Helmbold 1942; Anderson, Fundamentals of Aerodynamics,
  // sec. 5.3). At A = 8 lifting-line theory gives 2 pi / (1 + 2/A), 2.4 % higher. Tolerance 2 %:
  // Helmbold's own error plus the lattice error at 8 x 32 panels (see the refinement test).
  const double A = 8.0, alpha = 2.0 * deg;
  const Case c = testing::elliptic_wing(A, 8, 32, alpha);
  const double area = pi * c.rotor.radius * 1.0 / 4.0;
  const WingResult r = solve_wing(c, area);
  const double slope = r.cl / alpha;
  const double helmbold = 2.0 * pi * A / (2.0 + std::sqrt(A * A + 4.0));
  std::printf("elliptic A=8: CL_alpha %.4f, Helmbold %.4f, lifting line %.4f\n", slope, helmbold,
              2 * pi / (1 + 2 / A));
  EXPECT_NEAR(slope / helmbold, 1.0, 0.02);
}

TEST(SteadyWing, EllipticWingHasUniformSectionLift) {
  // An elliptic planform has elliptic loading and uniform downwash, so every section carries the
  // same lift coefficient (Prandtl's lifting line). Checked on the inner 80 % of the span, where
  // the lattice resolves the chord; tolerance 3 % of the mean (tip strips of a few mm chord carry
  // the discretisation error of the vortex lattice at the wing tips).
  const double A = 8.0, alpha = 3.0 * deg;
  const Case c = testing::elliptic_wing(A, 8, 32, alpha);
  const WingResult r = solve_wing(c, pi * c.rotor.radius / 4.0);
  const int ns = static_cast<int>(r.section_cl.size());
  for (int j = ns / 10 + 1; j < ns - ns / 10 - 1; ++j)
    EXPECT_NEAR(r.section_cl[j] / r.cl, 1.0, 0.03) << "strip " << j;
}

// Glauert's lifting-line solution for a rectangular wing (monoplane equation, collocation at
// N stations, symmetric odd terms): an independent reference computed here, not by the panels.
double lifting_line_slope_rectangular(double A, int n_terms) {
  const int N = n_terms;
  std::vector<double> M(N * N), rhs(N, 1.0), An(N);
  const double a0 = 2.0 * pi, mu = a0 / (4.0 * A);  // mu = a0 c / (4 b), c / b = 1 / A
  for (int i = 0; i < N; ++i) {
    const double th = (i + 1) * pi / (2.0 * N);  // half span, theta in (0, pi/2]
    for (int k = 0; k < N; ++k) {
      const int n = 2 * k + 1;
      M[i * N + k] = std::sin(n * th) * (1.0 + mu * n / std::sin(th));
    }
    rhs[i] = mu;  // times alpha: A_n scale with alpha; use alpha = 1
  }
  // Gaussian elimination (small dense system).
  for (int p = 0; p < N; ++p) {
    for (int r = p + 1; r < N; ++r) {
      const double f = M[r * N + p] / M[p * N + p];
      for (int k = p; k < N; ++k) M[r * N + k] -= f * M[p * N + k];
      rhs[r] -= f * rhs[p];
    }
  }
  for (int p = N - 1; p >= 0; --p) {
    double s = rhs[p];
    for (int k = p + 1; k < N; ++k) s -= M[p * N + k] * An[k];
    An[p] = s / M[p * N + p];
  }
  return pi * A * An[0];  // CL = pi A A_1
}

TEST(SteadyWing, RectangularLiftSlopeMatchesLiftingLineAtHighAspectRatio) {
  // At A = 12 lifting-line theory (Glauert) is within ~1.5 % of lifting-surface theory for a
  // rectangular wing of this aspect ratio (lifting-line theory ignores the chordwise extent and
  // overpredicts; the lifting-surface correction decays like 1/A). Tolerance 3.5 %: that model
  // difference plus the first-order lattice error at 6 x 40 panels (refinement test below).
  const double A = 12.0, alpha = 2.0 * deg;
  const Case c = testing::rectangular_wing(A, 6, 40, alpha);
  const WingResult r = solve_wing(c, A * 1.0);
  const double slope = r.cl / alpha;
  const double ll = lifting_line_slope_rectangular(A, 40);
  std::printf("rectangular A=12: CL_alpha %.4f, lifting line %.4f\n", slope, ll);
  EXPECT_NEAR(slope / ll, 1.0, 0.035);
}

TEST(SteadyWing, LiftSlopeConvergesUnderPanelRefinement) {
  // Rectangular wing A = 4 refined by 2 in both directions (3 x 8, 6 x 16, 12 x 32). A vortex
  // lattice converges at about first order in the panel size here: the loading of a rectangular
  // tip edge is singular (square-root behaviour of the side-edge flow), which limits the order
  // to ~1 (K&P sec. 12.3 show the same slow approach). The observed order from the three levels
  // must lie in [0.6, 2.5] and the differences must shrink; a lattice with misplaced rings or
  // collocation points converges to a wrong limit with order ~0, or not at all.
  const double A = 4.0, alpha = 2.0 * deg;
  double cl[3];
  for (int k = 0; k < 3; ++k) {
    const int f = 1 << k;
    cl[k] = solve_wing(testing::rectangular_wing(A, 3 * f, 8 * f, alpha), A).cl / alpha;
  }
  const double d1 = std::abs(cl[1] - cl[0]), d2 = std::abs(cl[2] - cl[1]);
  const double order = std::log2(d1 / d2);
  std::printf("A=4 refinement: %.5f %.5f %.5f, observed order %.2f\n", cl[0], cl[1], cl[2], order);
  EXPECT_LT(d2, d1);
  EXPECT_GT(order, 0.6);
  EXPECT_LT(order, 2.5);
}

}  // namespace
}  // namespace rw::panel
