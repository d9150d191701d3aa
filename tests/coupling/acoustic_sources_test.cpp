#include "cpu/coupling/acoustic_sources.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/units.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/acoustics/rigid_blade_surface.hpp"
#include "cpu/panel/rotor_solver.hpp"

namespace rw::coupling {
namespace {

TEST(ObserverSet, GridSpansOriginToOriginPlusBothEdges) {
  ObserverGroup g;
  g.kind = ObserverKind::grid;
  g.origin = {-4.0, -2.69, -2.215};
  g.axis_u = {8.0, 0.0, 0.0};
  g.axis_v = {0.0, 5.39, 0.0};
  g.count_u = 17;
  g.count_v = 13;
  const acoustics::ObserverSet s = acoustics::observer_set(g);
  ASSERT_EQ(s.positions_m.size(), 221u);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const Vec3& p : s.positions_m) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    EXPECT_NEAR(p.z, -2.215, 1e-12);
  }
  EXPECT_NEAR(xmin, -4.0, 1e-12);
  EXPECT_NEAR(xmax, 4.0, 1e-12);
  EXPECT_NEAR(ymin, -2.69, 1e-12);
  EXPECT_NEAR(ymax, 2.70, 1e-12);
}

// The HART II plane is level in the tunnel, 2.215 m below the hub; with the shaft tilted aft by
// 5.3 deg it is tilted in hub axes: its centre moves to (2.215 sin a, 0, -2.215 cos a) and its
// streamwise edge to (cos a, 0, sin a), the direction of the tunnel flow in hub axes.
TEST(ObserverSet, TunnelCoordinatesTurnIntoHubAxesByTheShaftAngle) {
  ObserverGroup g;
  g.kind = ObserverKind::grid;
  g.origin = {-4.0, -2.69, -2.215};
  g.axis_u = {8.0, 0.0, 0.0};
  g.axis_v = {0.0, 5.39, 0.0};
  g.count_u = 17;
  g.count_v = 13;
  const double a = 5.3 * deg;
  const acoustics::ObserverSet s = acoustics::observer_set(g, a);
  const Vec3 centre = 0.5 * (s.positions_m.front() + s.positions_m.back());
  EXPECT_NEAR(centre.x, 2.215 * std::sin(a), 1e-12);
  EXPECT_NEAR(centre.y, 0.005, 1e-12);
  EXPECT_NEAR(centre.z, -2.215 * std::cos(a), 1e-12);
  EXPECT_NEAR(s.u_axis.x, std::cos(a), 1e-12);
  EXPECT_NEAR(s.u_axis.z, std::sin(a), 1e-12);
  for (const Vec3& p : s.positions_m)  // every microphone stays 2.215 m below the hub in the tunnel
    EXPECT_NEAR(-std::sin(a) * p.x + std::cos(a) * p.z, -2.215, 1e-12);
}

// A hovering rotor at zero pitch with a symmetric section: the surfaces the panel solver places
// step by step, recorded as acoustic sources, must give the thickness noise of the acoustics'
// own rigid-blade description of the same blade (same cosine chordwise and uniform spanwise
// mesh). Geometry, centroid velocities, chord directions or the azimuth origin wrong in the
// recorder would change the pulse by O(1); both mesh the blade alike but build panel centroids
// and thickness facets in slightly different ways, so the waveforms differ slightly (measured 0.1 % of the peak-to-peak pressure); 1 % leaves room for that
// and nothing else.
TEST(SurfaceSourceRecorder, PanelSurfacesReproduceRigidBladeThicknessNoise) {
  Case c;
  c.name = "recorder";
  c.rotor.blades = 2;
  c.rotor.radius = 1.0;
  c.rotor.root_cutout = 0.2;
  c.rotor.airfoils = {{"NACA0012", "", "0012", 0.12, 0.0}};
  c.rotor.stations = {{0.2, 1.0}, {0.08, 0.08}, {0.0, 0.0}, {0.0, 0.0}, {"NACA0012", "NACA0012"}};
  c.operating.omega = 200.0;
  c.operating.speed_of_sound = 340.0;
  c.discretisation.chordwise_panels = 6;
  c.discretisation.spanwise_panels = 12;
  c.discretisation.chordwise_spacing = Spacing::cosine;
  c.discretisation.spanwise_spacing = Spacing::uniform;
  c.discretisation.azimuth_step = 5.0 * deg;
  const int steps = 72;

  panel::RotorSolver solver(c, Backend::cpu);
  SurfaceSourceRecorder recorder(solver);
  for (int s = 0; s < steps; ++s) {
    solver.advance();
    recorder.record(solver);
  }
  const acoustics::SurfaceSourceHistory recorded = recorder.last_period(steps);

  acoustics::RigidBladeRotor rigid;
  rigid.blade_count = 2;
  rigid.radius_m = 1.0;
  rigid.root_cutout_m = 0.2;
  rigid.chord_m = 0.08;
  rigid.thickness_ratio = 0.12;
  rigid.omega_rad_s = 200.0;
  // Blade 0's azimuth at source time 0, from its azimuth at the last recorded step.
  rigid.psi0_rad = solver.azimuth(0) - 200.0 * recorded.frames.back().tau_s;
  rigid.chordwise_panels = 6;
  rigid.spanwise_panels = 12;
  const acoustics::SurfaceSourceHistory reference = acoustics::rigid_blade_history(rigid, steps);

  const acoustics::Medium air{1.225, 340.0};
  const acoustics::HubMotion still = acoustics::flight_frame({0, 0, 0}, true);
  const acoustics::ObserverSet mic = acoustics::point_observers({{0.0, -3.0, 0.0}});
  acoustics::ObserverTimeGrid grid;
  grid.n_samples = 256;
  const auto a = acoustics::evaluate_noise(acoustics::surface_emission(recorded, air, still, true, false),
                                           mic, air, still, grid);
  const auto b = acoustics::evaluate_noise(acoustics::surface_emission(reference, air, still, true, false),
                                           mic, air, still, grid);
  const auto& pa = a.signals[0].thickness_pa;
  const auto& pb = b.signals[0].thickness_pa;
  ASSERT_EQ(pa.size(), pb.size());
  const auto [lo, hi] = std::minmax_element(pb.begin(), pb.end());
  const double p2p = *hi - *lo;
  ASSERT_GT(p2p, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, std::abs(pa[i] - pb[i]));
  EXPECT_LT(worst, 0.01 * p2p) << "peak-to-peak " << p2p << " Pa";
}

}  // namespace
}  // namespace rw::coupling
