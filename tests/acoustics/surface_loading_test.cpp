// Loading noise from panel pressure jumps (the panel method's entry point) against the compact
// line carrying the same section forces, and the periodic extension of one revolution against
// an aperiodic multi-revolution history.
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

// A uniform pressure jump dp on every panel of a flat (zero pitch) blade pushes the fluid with
// -dp A e_z per panel, so a compact line with f_axial = -dp c per unit span at mid-chord (the
// pitch axis is put there) is the same force distribution, compacted chordwise. The difference
// of the loading signals is chordwise non-compactness and must fall at second order as the chord
// is halved (observed order 2 within 0.3), checking the sign and the area bookkeeping of the
// surface loading path (a sign or factor error would leave an O(1) difference).
double loading_difference(double chord) {
  RigidBladeRotor r;
  r.blade_count = 2;
  r.radius_m = 1.0;
  r.root_cutout_m = 0.3;
  r.chord_m = chord;
  r.omega_rad_s = 0.6 * kC;
  r.pitch_axis_chord = 0.5;
  r.chordwise_panels = 12;
  r.spanwise_panels = 14;
  const double dp = 2000.0;  // Pa, lift along +z
  const int steps = 720;
  const Medium medium{kRho, kC};
  const HubMotion still = flight_frame(Vec3{}, true);
  const ObserverSet obs = point_observers({Vec3{2.0, 0.5, -1.5}});
  ObserverTimeGrid grid;
  grid.n_samples = 512;
  const EmissionSet surf =
      surface_emission(rigid_blade_history(r, steps, [dp](int, int, double) { return dp; }), medium,
                       still, false, true);
  CompactLineRotor line;
  line.blade_count = 2;
  line.omega_rad_s = r.omega_rad_s;
  const double width = (r.radius_m - r.root_cutout_m) / r.spanwise_panels;
  for (double rad : strip_radii(r))
    line.stations.push_back(CompactLineStation{rad, width, 0.0, -dp * chord, 0.0, 0.0});
  const EmissionSet cl = compact_line_emission(
      line, still, SourceTimeAxis::one_revolution(r.omega_rad_s, steps), false, true);
  const NoiseResult a = evaluate_noise(surf, obs, medium, still, grid);
  const NoiseResult b = evaluate_noise(cl, obs, medium, still, grid);
  double d2 = 0.0, b2 = 0.0;
  for (int j = 0; j < grid.n_samples; ++j) {
    d2 += std::pow(a.signals[0].loading_pa[j] - b.signals[0].loading_pa[j], 2);
    b2 += std::pow(b.signals[0].loading_pa[j], 2);
  }
  const double e = std::sqrt(d2 / b2);
  std::printf("chord %.3f m: panel vs compact loading, rel. L2 %.4e\n", chord, e);
  return e;
}

TEST(SurfaceLoading, PressureJumpsConvergeToCompactForces) {
  const double e1 = loading_difference(0.16), e2 = loading_difference(0.08);
  const double e3 = loading_difference(0.04);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.3);
}

// Wind-tunnel frame (hub and microphones fixed, flow 40 m/s along +x, shaft-tilted stream with a
// z component): one revolution extended periodically must equal the same rotor sampled over three
// revolutions as an aperiodic history and evaluated at the same observer times inside its window.
// Same kinematics, same samples, same interpolation: agreement to round-off (1e-10 of peak).
TEST(PeriodicExtension, OneRevolutionEqualsAperiodicHistory) {
  CompactLineRotor rotor;
  rotor.blade_count = 3;
  rotor.omega_rad_s = 150.0;
  for (double rad : {0.5, 0.7, 0.9})
    rotor.stations.push_back(CompactLineStation{rad, 0.2, 4e-4, -300.0 * rad, 10.0, 25.0});
  const HubMotion tunnel = wind_tunnel_frame(Vec3{40.0, 0.0, -3.5});
  const Medium medium{kRho, kC};
  const ObserverSet obs = point_observers({Vec3{2.5, -1.0, -1.2}, Vec3{-3.0, 0.2, 0.4}});
  const int steps = 360;
  const double rev = 2.0 * pi / rotor.omega_rad_s;
  const EmissionSet one = compact_line_emission(
      rotor, tunnel, SourceTimeAxis::one_revolution(rotor.omega_rad_s, steps));
  ObserverTimeGrid grid;
  grid.n_samples = 400;
  const NoiseResult per = evaluate_noise(one, obs, medium, tunnel, grid);

  const SourceTimeAxis three{-rev, rev / steps, 3 * steps + 1, false};
  const EmissionSet many = compact_line_emission(rotor, tunnel, three);
  for (std::size_t o = 0; o < obs.positions_m.size(); ++o) {
    ObserverTimeGrid ex;
    ex.mode = ObserverTimeGrid::Mode::explicit_times;
    ex.times_s = per.signals[o].t_s;
    const NoiseResult ap =
        evaluate_noise(many, point_observers({obs.positions_m[o]}), medium, tunnel, ex);
    double peak = 0.0, err = 0.0;
    for (std::size_t j = 0; j < ex.times_s.size(); ++j) {
      peak = std::max(peak, std::abs(per.signals[o].total_pa(j)));
      err = std::max(err, std::abs(per.signals[o].total_pa(j) - ap.signals[0].total_pa(j)));
    }
    EXPECT_LT(err, 1e-10 * peak) << "observer " << o;
  }
}

}  // namespace
}  // namespace rw::acoustics
