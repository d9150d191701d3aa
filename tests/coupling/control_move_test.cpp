// A trim update moved over a quarter revolution against one made at once, on the reduced HART II
// blade pair in hover: a step in the pitch is an impulse in its rate, which the loads' dGamma/dt
// and the lattice's pitching moment hand to the torsion mode; the moved update reaches the same
// new torsion without the kick.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "common/units.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"
#include "reduced_case.hpp"

namespace rw::coupling {
namespace {

constexpr double kStepDeg = 2.5;

// Hover under the prescribed wake, loads ramped over the first revolution: steady loads after it.
Case hover(double move_revolutions) {
  Case c = test::reduced_hart2_hover(3.0);
  c.operating.trim->move_revolutions = move_revolutions;
  c.schedule.prescribed_early_wake = true;
  c.schedule.wake_start_revolution = 2.9;
  c.schedule.load_ramp_revolutions = 1.0;
  c.discretisation.azimuth_step = to_rad(kStepDeg);
  c.discretisation.linear_load_extrapolation = true;
  return c;
}

// Blade 0's tip torsion (rad) after each of `steps` steps.
std::vector<double> torsion(AeroelasticSolver& s, int steps) {
  std::vector<double> out;
  for (int k = 0; k < steps; ++k) {
    s.advance();
    out.push_back(s.tip(0).torsion_rad);
  }
  return out;
}

TEST(ControlMove, QuarterRevolutionMoveLeavesNoTorsionKick) {
  const int per_rev = static_cast<int>(std::lround(360.0 / kStepDeg));
  const int before = per_rev + per_rev / 4, after = per_rev;
  AeroelasticSolver ref(hover(0.25), Backend::cpu), at_once(hover(0.0), Backend::cpu),
      moved(hover(0.25), Backend::cpu);
  for (AeroelasticSolver* s : {&ref, &at_once, &moved}) torsion(*s, before);
  TrimControls u = ref.controls();
  u.collective += to_rad(1.0);
  at_once.set_controls(u);
  moved.set_controls(u);
  const std::vector<double> r = torsion(ref, after), a = torsion(at_once, after),
                            m = torsion(moved, after);
  const auto peak = [&](const std::vector<double>& x) {
    double p = 0.0;
    for (int k = 0; k < after; ++k) p = std::max(p, std::abs(x[k] - r[k]));
    return p;
  };
  // The new torsion: the mean change over the last eighth of the revolution after the update.
  const auto settled = [&](const std::vector<double>& x) {
    double sum = 0.0;
    for (int k = after - per_rev / 8; k < after; ++k) sum += x[k] - r[k];
    return sum / (per_rev / 8);
  };
  std::printf(
      "[ info ] tip torsion change, peak / settled (deg): at once %.3f / %.4f, moved %.3f / "
      "%.4f\n",
      to_deg(peak(a)), to_deg(settled(a)), to_deg(peak(m)), to_deg(settled(m)));
  // Measured: peaks 1.09 and 0.18 deg (the moved one's comes during the move, while the pitch
  // rate is up), settled -0.043 and -0.043 deg a revolution after the update, both still
  // drifting slowly with the inflow. The at-once peak is the impulse of a
  // pitch rate of 1 deg in one step; the move's rate peaks 24 times lower. Both reach the same
  // new torsion, to a quarter of its change.
  EXPECT_LT(peak(m), 0.3 * peak(a));
  EXPECT_NEAR(settled(m), settled(a), 0.25 * std::abs(settled(a)));
}

}  // namespace
}  // namespace rw::coupling
