// Blade mesh and kinematics: planform, pitch, precone, azimuth, body velocity, deflections.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.hpp"
#include "cpu/panel/blade_geometry.hpp"
#include "cpu/panel/rotor_kinematics.hpp"
#include "cpu/panel/surface_panels.hpp"
#include "tests/panel/caradonna_tung_case.hpp"

namespace rw::panel {
namespace {

Case hover_case() { return testing::caradonna_tung(8.0, 4, 10, 5.0, 1.0); }

TEST(BladeGeometry, ChordPitchAndPreconeOfTheMesh) {
  Case c = hover_case();
  const BladeGeometry g(c.rotor, c.discretisation);
  std::vector<Vec3> x, v;
  const double theta = 8.0 * deg;
  g.build(theta, 0.0, {}, x, v);
  const int nc = g.chordwise_panels();
  for (int j = 0; j <= g.spanwise_panels(); ++j) {
    const Vec3 le = x[j * (nc + 1)], te = x[j * (nc + 1) + nc];
    // Chord length exact; nose-up pitch: leading edge above the trailing edge by c sin(theta)
    // (the precone tilts the section by only 0.5 deg about a perpendicular axis: 4e-5 relative).
    EXPECT_NEAR(norm(te - le), 0.1905, 1e-12);
    EXPECT_NEAR((le.z - te.z) / (0.1905 * std::sin(theta)), 1.0, 1e-3);
    // Leading edge faces the direction of rotation (+y for a counter-clockwise rotor at psi 0).
    EXPECT_GT(le.y, te.y);
    // The pitch-axis point (quarter chord) lies on the coned axis: z = r tan(precone).
    const Vec3 qc = le + (te - le) * 0.25;
    EXPECT_NEAR(qc.z, qc.x * std::tan(0.5 * deg), 1e-12);
  }
  EXPECT_NEAR(g.node_radius().front(), 0.2 * 1.143, 1e-15);
  EXPECT_NEAR(g.node_radius().back(), 1.143, 1e-15);
}

TEST(BladeGeometry, RigidDeflectionMovesAndTurnsTheMesh) {
  // A deflection field that is one rigid motion (translation d, small rotation about the pitch
  // axis) must move every node by exactly that motion: the elastic coupling's path into the mesh.
  Case c = hover_case();
  c.rotor.precone = 0.0;
  const BladeGeometry g(c.rotor, c.discretisation);
  std::vector<Vec3> x0, v0, x1, v1;
  g.build(0.1, 0.0, {}, x0, v0);
  const Vec3 d{0.01, -0.02, 0.03}, rot{0.05, 0.0, 0.0}, vel{1.0, 2.0, 3.0}, w{0.0, 0.0, 4.0};
  std::vector<StationDeflection> defl(g.spanwise_panels() + 1, StationDeflection{d, rot, vel, w});
  g.build(0.1, 0.0, defl, x1, v1);
  const int nc = g.chordwise_panels();
  for (int j = 0; j <= g.spanwise_panels(); ++j)
    for (int i = 0; i <= nc; ++i) {
      const int k = j * (nc + 1) + i;
      const Vec3 axis{g.node_radius()[j], 0.0, 0.0};
      const Vec3 expect = axis + d + rotate_by_vector(rot, x0[k] - axis);
      EXPECT_NEAR(norm(x1[k] - expect), 0.0, 1e-13);
      const Vec3 vexp = vel + cross(w, x1[k] - axis - d);
      EXPECT_NEAR(norm(v1[k] - vexp), 0.0, 1e-12);
    }
}

TEST(RotorKinematics, PitchHarmonicsAndRate) {
  Case c = hover_case();
  c.operating.pitch = PitchControl{0.1, 0.02, -0.03, {PitchHarmonic{3, 0.004, 0.005}}};
  const RotorKinematics k(c, 0.0);
  const double psi = 0.7;
  const double t = 0.0;  // no ramp in this case: the time does not matter
  EXPECT_NEAR(k.pitch(psi, t),
              0.1 + 0.02 * std::cos(psi) - 0.03 * std::sin(psi) + 0.004 * std::cos(3 * psi) +
                  0.005 * std::sin(3 * psi),
              1e-15);
  // Rate by central differences in time (psi = Omega t): step 1e-6 rad, error ~1e-10.
  const double h = 1e-6;
  EXPECT_NEAR(k.pitch_rate(psi, t),
              (k.pitch(psi + h, t) - k.pitch(psi - h, t)) / (2 * h) * k.omega(), 1e-7);
  EXPECT_NEAR(k.azimuth(1, 0.0), pi, 1e-15);  // two blades, 180 deg apart
}

// The start ramp: zero pitch at t = 0, half of it at mid-ramp (3/4 - 2/8 = 1/2), all of it from
// the ramp's end on, and a rate that is the time derivative of pitch(azimuth(t), t) (central
// differences, step 1e-7 of the ramp: error ~1e-9 of the rate's scale; 1e-7 allowed).
TEST(RotorKinematics, PitchRampStartsFromZeroSmoothly) {
  Case c = hover_case();
  c.operating.pitch = PitchControl{0.1, 0.02, -0.03, {}};
  c.schedule.pitch_ramp_revolutions = 1.0;
  const RotorKinematics k(c, 0.0);
  const double T = 2.0 * pi / k.omega();
  const double psi = 0.7;
  const double full = k.pitch(psi, 2.0 * T);
  EXPECT_NEAR(full, 0.1 + 0.02 * std::cos(psi) - 0.03 * std::sin(psi), 1e-15);
  EXPECT_EQ(k.pitch(psi, 0.0), 0.0);
  EXPECT_EQ(k.pitch_rate(psi, 0.0), 0.0);  // smooth start: no jump in rate either
  EXPECT_NEAR(k.pitch(psi, 0.5 * T), 0.5 * full, 1e-15);
  for (const double t : {0.1 * T, 0.3 * T, 0.8 * T, 1.5 * T}) {
    const double h = 1e-7 * T;
    const auto f = [&](double s) { return k.pitch(k.azimuth(0, s), s); };
    EXPECT_NEAR(k.pitch_rate(k.azimuth(0, t), t), (f(t + h) - f(t - h)) / (2 * h), 1e-7) << t;
  }
}

// A move of the controls (a trim update) follows the start ramp's curve from the controls in
// force: it starts with their pitch and rate (no jump in either), is half way at half time, ends
// on the target, and its rate is the derivative of its pitch. A second move, begun half way,
// starts from where the first had got to.
TEST(RotorKinematics, ControlMoveIsSmoothFromTheControlsInForce) {
  Case c = hover_case();
  c.operating.pitch = PitchControl{0.1, 0.02, -0.03, {{2, 0.004, -0.002}}};
  RotorKinematics k(c, 0.0);
  const RotorKinematics before = k;
  const double T = 2.0 * pi / k.omega(), t0 = 1.3 * T, d = 0.25 * T;
  PitchControl to = c.operating.pitch;
  to.collective = 0.12;
  to.cyclic_sin = -0.01;
  k.move_controls(to, t0, d);
  const auto theta = [](const PitchControl& p, double psi) {
    return p.collective + p.cyclic_cos * std::cos(psi) + p.cyclic_sin * std::sin(psi) +
           0.004 * std::cos(2 * psi) - 0.002 * std::sin(2 * psi);
  };
  for (const double psi : {0.3, 2.0}) {
    EXPECT_EQ(k.pitch(psi, t0), before.pitch(psi, t0));
    EXPECT_EQ(k.pitch_rate(psi, t0), before.pitch_rate(psi, t0));
    EXPECT_NEAR(k.pitch(psi, t0 + 0.5 * d), 0.5 * (theta(c.operating.pitch, psi) + theta(to, psi)),
                1e-15);
    EXPECT_NEAR(k.pitch(psi, t0 + d), theta(to, psi), 1e-15);
    // After the move, only the rotation through the target's harmonics is left in the rate.
    const double dpsi = -to.cyclic_cos * std::sin(psi) + to.cyclic_sin * std::cos(psi) -
                        0.008 * std::sin(2 * psi) - 0.004 * std::cos(2 * psi);
    EXPECT_NEAR(k.pitch_rate(psi, t0 + d), dpsi * k.omega(), 1e-12);
  }
  const auto f = [&](double s) { return k.pitch(k.azimuth(0, s), s); };
  for (const double t : {t0 + 0.1 * d, t0 + 0.5 * d, t0 + 0.9 * d}) {
    const double h = 1e-7 * T;
    EXPECT_NEAR(k.pitch_rate(k.azimuth(0, t), t), (f(t + h) - f(t - h)) / (2 * h), 1e-7) << t;
  }
  RotorKinematics again = k;
  again.move_controls(c.operating.pitch, t0 + 0.5 * d, d);
  EXPECT_NEAR(again.pitch(0.3, t0 + 0.5 * d), k.pitch(0.3, t0 + 0.5 * d), 1e-15);
  EXPECT_NEAR(again.pitch(0.3, t0 + 1.5 * d), theta(c.operating.pitch, 0.3), 1e-15);
}

TEST(RotorKinematics, ForwardFlightFreeStreamWithShaftTilt) {
  // Tunnel stream U along +x; shaft tilted aft by 5 deg: in the hub frame the stream comes up
  // through the disc at 5 deg.
  Case c = hover_case();
  c.operating.free_stream = 30.0;
  c.operating.shaft_angle = 5.0 * deg;
  const RotorKinematics k(c, 0.0);
  EXPECT_NEAR(k.free_stream().x, 30.0 * std::cos(5.0 * deg), 1e-12);
  EXPECT_NEAR(k.free_stream().z, 30.0 * std::sin(5.0 * deg), 1e-12);
  // Blade frame to hub frame at psi = 90 deg: the radial axis points to +y.
  const Vec3 h = k.to_hub(Vec3{1.0, 0.0, 0.0}, pi / 2);
  EXPECT_NEAR(h.y, 1.0, 1e-15);
}

TEST(SurfacePanels, NormalsAreasAndCollocationOfAFlatPlate) {
  // Flat plate chord 1 in x, span 2 in y, 2 x 2 uniform panels: areas 0.5, normals +z, collocation
  // points at the three-quarter chord of each panel (K&P sec. 12.3).
  std::vector<Vec3> n, v(9);
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) n.push_back(Vec3{0.5 * i, 1.0 * j, 0.0});
  SurfacePanels s;
  build_surface_panels(n, v, 2, 2, 1, s);
  for (int p = 0; p < 4; ++p) {
    EXPECT_NEAR(s.area[p], 0.5, 1e-15);
    EXPECT_NEAR(s.normal[p].z, 1.0, 1e-15);
  }
  EXPECT_NEAR(s.colloc[0].x, 0.375, 1e-15);
  EXPECT_NEAR(s.colloc[1].x, 0.875, 1e-15);
  EXPECT_NEAR(s.colloc[3].y, 1.5, 1e-15);
  // Trailing-edge ring nodes a quarter panel behind the trailing edge.
  EXPECT_NEAR(s.te[0].x, 1.125, 1e-15);
}

}  // namespace
}  // namespace rw::panel
