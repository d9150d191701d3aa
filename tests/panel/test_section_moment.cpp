// The lattice's quarter-chord moment in steady flow: a flat plate's chordwise loading has its
// centre at the quarter chord and a mean line's adds the thin-airfoil moment at any angle of
// attack, so the unsteady part the sections add to the table's moment (SectionLoad::cm_unsteady,
// the lattice's moment less the mean line's on the same chordwise panels) is nil in steady flow,
// whatever the camber.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/panel/camber_line.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "cpu/panel/spacing.hpp"
#include "tests/panel/caradonna_tung_case.hpp"
#include "tests/panel/wing_cases.hpp"

namespace rw::panel {
namespace {

struct MidSpan {
  double cl = 0.0;
  double cm_lattice = 0.0;  // the lattice's own moment about the quarter chord
  double unsteady = 0.0;    // what the section loads add to the table's moment
};

// Mid-span section of a rectangular wing of aspect ratio 20 (trailing-vortex downwash nearly
// uniform along the chord there), 8 cosine-spaced chordwise panels, frozen straight wake.
MidSpan mid_span(const std::string& mean_line, double alpha) {
  Case c = testing::wing_case(
      20.0, [](double) { return 1.0; }, 8, 20, alpha, 10.0, Spacing::uniform);
  c.rotor.airfoils[0].camber_line = mean_line;
  SolverOptions o;
  o.initial_azimuth = pi / 2;
  RotorSolver s(c, make_cpu_panel_kernels(), nullptr, nullptr, o);
  s.solve_steady(1000.0 * c.rotor.radius);
  const SectionLoad& L = s.section_loads(0)[c.discretisation.spanwise_panels / 2];
  const double cm = L.cm_unsteady + CamberLine(mean_line).lattice_quarter_chord_moment(
                                        node_distribution(Spacing::cosine, 8));
  std::printf("[ info ] %s at %.0f deg: cl %.4f, lattice cm_c/4 %.5f\n", mean_line.c_str(),
              to_deg(alpha), L.cl, cm);
  return {L.cl, cm, L.cm_unsteady};
}

TEST(SectionMoment, FlatPlateLoadsCentreOnTheQuarterChord) {
  // Thin-airfoil theory: cm_c/4 = 0 at every angle. Tolerance 0.002, the moment of the lift
  // (cl 0.5) moved by 0.4 % of the chord.
  for (const double alpha : {2.0 * deg, 5.0 * deg}) {
    const MidSpan m = mid_span("0012", alpha);
    EXPECT_GT(m.cl, 0.15);
    EXPECT_NEAR(m.cm_lattice, 0.0, 0.002);
    EXPECT_NEAR(m.unsteady, 0.0, 0.002);
  }
}

TEST(SectionMoment, MeanLineMomentIsTheTwoDimensionalLatticesAtAnyAngle) {
  // NACA 2412 mean line: the mid-span moment is the two-dimensional lattice's on the same 8
  // chordwise panels (-0.0551, against -0.0531 by thin-airfoil theory), which the section loads
  // subtract (the two-dimensional solve is checked against thin-airfoil theory in
  // CamberLine.LatticeMomentTendsToThinAirfoilTheory, the three-dimensional moment here against
  // it). Tolerance 0.0002, a tenth of the lattice's own discretisation error; between 0
  // and 5 deg (cl 0.19 to 0.71) the moment changes by under 0.001.
  const double lattice =
      CamberLine("2412").lattice_quarter_chord_moment(node_distribution(Spacing::cosine, 8));
  const MidSpan low = mid_span("2412", 0.0), high = mid_span("2412", 5.0 * deg);
  std::printf("[ info ] two-dimensional lattice cm_c/4 %.5f\n", lattice);
  EXPECT_GT(high.cl - low.cl, 0.4);
  EXPECT_NEAR(low.cm_lattice, lattice, 0.0002);
  EXPECT_NEAR(high.cm_lattice, lattice, 0.001);
}

// Theodorsen (NACA Report 496): about the quarter chord, where the circulatory lift acts, a thin
// section pitching about that point carries only the non-circulatory moment
//   cm = -(pi/4) c dtheta/dt / V - (3 pi/64) c^2 d2theta/dt2 / V^2,
// whatever the wake does to the lift. The Caradonna-Tung rotor (rigid, hover, free wake) pitches
// at 4/rev by 1 deg, reduced frequency k = 4 Omega b / V = 0.44 at 0.75 R. A least-squares fit of
// that section's cm_unsteady over the last revolution to 1, c dtheta/dt / V and the in-phase
// c^2 d2theta/dt2 / V^2 gives the rate coefficient of the lattice with nc chordwise panels.
double pitch_rate_coefficient(int nc) {
  Case c = testing::caradonna_tung(5.0, nc, 10, 2.5, 1.25);
  c.operating.pitch.higher_harmonics.push_back({.order = 4, .cosine = 1.0 * deg, .sine = 0.0});
  RotorSolver s(c, Backend::cpu);
  const int per_rev = static_cast<int>(std::lround(2.0 * pi / c.discretisation.azimuth_step));
  const int steps = static_cast<int>(std::lround(c.schedule.revolutions * per_rev));
  int j = 0;
  std::vector<double> cm, rate, accel;
  double previous_rate = 0.0;
  for (int k = 0; k < steps; ++k) {
    s.advance();
    const auto& loads = s.section_loads(0);
    const double r_ref = 0.75 * c.rotor.radius;
    if (k == 0)
      for (int i = 0; i < static_cast<int>(loads.size()); ++i)
        if (std::abs(loads[i].r - r_ref) < std::abs(loads[j].r - r_ref)) j = i;
    const SectionLoad& L = loads[j];
    const double dq = (L.pitch_rate - previous_rate) / s.dt();
    previous_rate = L.pitch_rate;
    if (k < steps - per_rev) continue;
    cm.push_back(L.cm_unsteady);
    rate.push_back(L.chord * L.pitch_rate / L.speed);
    accel.push_back(L.chord * L.chord * dq / (L.speed * L.speed));
  }
  Eigen::MatrixXd a(cm.size(), 3);
  Eigen::VectorXd y(cm.size());
  for (std::size_t k = 0; k < cm.size(); ++k) {
    a.row(k) << 1.0, rate[k], accel[k];
    y(k) = cm[k];
  }
  const Eigen::VectorXd f = a.colPivHouseholderQr().solve(y);
  std::printf(
      "[ info ] %d chordwise panels, r/R %.3f: cm_unsteady = %.5f %+.4f c dtheta/dt / V "
      "%+.4f c^2 d2theta/dt2 / V^2 (Theodorsen -0.7854, -0.1473)\n",
      nc, s.section_loads(0)[j].r / c.rotor.radius, f(0), f(1), f(2));
  return f(1);
}

// The lattice converges on Theodorsen's rate term under chordwise refinement, to first order (as
// its steady camber moment does): measured -0.989 at 6 panels, -0.879 at 12 (r/R 0.78), so the
// HART II blade's 10 panels damp its torsion some 15 % more than Theodorsen would. Bounds: within
// 15 % at 12 panels, and the error at 12 under 0.6 of that at 6 (first order: 0.5).
TEST(SectionMoment, PitchOscillationGivesTheodorsensNonCirculatoryMoment) {
  const double theodorsen = -0.25 * pi;
  const double coarse = pitch_rate_coefficient(6), fine = pitch_rate_coefficient(12);
  EXPECT_NEAR(fine / theodorsen, 1.0, 0.15);
  EXPECT_LT(std::abs(fine - theodorsen), 0.6 * std::abs(coarse - theodorsen));
}

}  // namespace
}  // namespace rw::panel
