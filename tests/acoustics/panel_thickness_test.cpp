// Panel-surface thickness noise (virtual upper and lower panels, Formulation 1A surface integral)
// against the compact-line thickness of the same blade. The compact line carries, per spanwise
// strip, the faceted section's area at the section's area centroid (the feathering axis is put
// there), so the two descriptions differ only by chordwise non-compactness: relative L2
// difference of one revolution of the thickness signal.
// Expected behaviour (Taylor expansion of the retarded source about the centroid; its first
// moment vanishes): the difference falls like (chord / wavelength)^2 in the far field, plus
// chord / distance terms close to the blade. So the test demands
//  - at a fixed observer, second-order convergence as the blade gets slenderer (chord halved at
//    fixed thickness ratio): observed order 2 within 0.3;
//  - at a fixed chord, a difference that decreases as the observer moves away (1.2 R -> 1.5 R
//    -> 3 R) onto the far-field plateau: 3 R and 10 R within 10 % of each other (measured: 1 %);
//  - at 10 R for the slenderest blade (c = 0.04 R) a difference below 0.5 %: the (k c)^2 term
//    scaled from the c = 0.16 R result (2.7 %) by (1/4)^2 is 0.17 %; the bound leaves a factor 3
//    for the part that is not yet asymptotic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/acoustics/rigid_blade_surface.hpp"

namespace rw::acoustics {
namespace {

constexpr double kC = 340.0, kRho = 1.2;

double relative_difference(double chord_m, double distance_over_r) {
  RigidBladeRotor rotor;
  rotor.blade_count = 1;
  rotor.radius_m = 1.0;
  rotor.root_cutout_m = 0.3;
  rotor.chord_m = chord_m;
  rotor.thickness_ratio = 0.12;
  rotor.omega_rad_s = 0.6 * kC / rotor.radius_m;
  rotor.chordwise_panels = 24;
  rotor.spanwise_panels = 14;
  const SectionProperties sec = faceted_section(rotor);
  rotor.pitch_axis_chord = sec.centroid_chord;
  const int n_steps = 720;
  const Medium medium{kRho, kC};
  const HubMotion still = flight_frame(Vec3{}, true);
  const ObserverSet obs = point_observers({distance_over_r * rotor.radius_m * Vec3{1.0, 0.0, 0.0}});
  ObserverTimeGrid grid;
  grid.n_samples = 512;

  const EmissionSet panels =
      surface_emission(rigid_blade_history(rotor, n_steps), medium, still, true, false);
  const NoiseResult rp = evaluate_noise(panels, obs, medium, still, grid);

  CompactLineRotor line;
  line.blade_count = 1;
  line.omega_rad_s = rotor.omega_rad_s;
  const double width = (rotor.radius_m - rotor.root_cutout_m) / rotor.spanwise_panels;
  for (double r : strip_radii(rotor))
    line.stations.push_back(CompactLineStation{r, width, sec.area_m2, 0.0, 0.0, 0.0});
  const EmissionSet compact = compact_line_emission(
      line, still, SourceTimeAxis::one_revolution(line.omega_rad_s, n_steps), true, false);
  const NoiseResult rc = evaluate_noise(compact, obs, medium, still, grid);

  double d2 = 0.0, c2 = 0.0;
  for (int j = 0; j < grid.n_samples; ++j) {
    d2 += std::pow(rp.signals[0].thickness_pa[j] - rc.signals[0].thickness_pa[j], 2);
    c2 += std::pow(rc.signals[0].thickness_pa[j], 2);
  }
  const double e = std::sqrt(d2 / c2);
  std::printf("chord %.3f m, observer at %.1f R: panel vs compact thickness, rel. L2 %.4e\n",
              chord_m, distance_over_r, e);
  return e;
}

TEST(PanelThickness, ConvergesToCompactAsBladeGetsSlenderer) {
  const double e1 = relative_difference(0.16, 3.0);
  const double e2 = relative_difference(0.08, 3.0);
  const double e3 = relative_difference(0.04, 3.0);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.3);
}

TEST(PanelThickness, ConvergesToCompactAsObserverMovesAway) {
  const double closest = relative_difference(0.08, 1.2);
  const double near = relative_difference(0.08, 1.5);
  const double mid = relative_difference(0.08, 3.0);
  const double far = relative_difference(0.08, 10.0);
  EXPECT_LT(near, closest);
  EXPECT_LT(mid, near);
  EXPECT_NEAR(far / mid, 1.0, 0.1);
  EXPECT_LT(relative_difference(0.04, 10.0), 0.005);
}

}  // namespace
}  // namespace rw::acoustics
