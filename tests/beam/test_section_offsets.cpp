// Gravity and the cross-section offsets: self-weight bending, torsion from a chordwise centre of
// gravity, bending from an axial force off the tension axis, and the moment of an aerodynamic
// load applied at an offset. Small loads, so the linear closed forms hold to ~1e-6 relative
// (geometric nonlinearity scales with the load squared); meshes of 16 and 32 elements are
// Richardson-extrapolated (second order), leaving O(h^4) ~1e-6: tolerance 1e-5 relative.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/beam/beam_test_helpers.hpp"

namespace rw::beam {
namespace {

SectionProperties section() {
  SectionProperties s = testing::stiff_section(1.0, 1.0, 1e6);
  s.EI3 = 4.0;
  s.GJ = 0.5;
  s.mass = 2.0;
  return s;
}

double rich(double coarse, double fine) { return (4.0 * fine - coarse) / 3.0; }

TEST(BeamOffsets, SelfWeightAndCentreOfGravityTorsion) {
  // q = m g = 2e-4 N/m down; c.g. 0.05 m ahead of the reference axis: torque m g y_c per length
  // about x; w_tip = -q L^4 / (8 EI2); tip twist = -(q y_c) L^2 / (2 GJ).
  const double g = 1e-4, yc = 0.05;
  double w[2], tw[2];
  int k = 0;
  for (int n : {16, 32}) {
    SectionProperties s = section();
    s.cg_y = yc;
    BeamSystem sys = testing::cantilever(s, 1.0, n);
    sys.set_gravity({0.0, 0.0, -g});
    sys.solve_steady(1);
    w[k] = sys.displacement(n)[2];
    tw[k] = 4.0 * std::atan(0.25 * sys.rotation_parameters(n)[0]);  // about x, small
    ++k;
  }
  const double q = 2.0 * g;
  EXPECT_NEAR(rich(w[0], w[1]) / (-q / 8.0), 1.0, 1e-5);
  EXPECT_NEAR(rich(tw[0], tw[1]) / (-q * yc / (2.0 * 0.5)), 1.0, 1e-5);
}

TEST(BeamOffsets, AxialForceOffTheTensionAxisBends) {
  // Tension axis 0.02 m above the reference axis; a tip force P along x at the reference axis has
  // the moment -z_t P about the tension axis: kappa2 = -z_t P / EI2, u3(L) = z_t P L^2 / (2 EI2)
  // (the fibres below the tension axis stretch more, so the beam curves up). P L^2 / EI = 1e-6,
  // so the beam-column stiffening by the tension (relative ~P L^2 / (3 EI)) stays below 1e-6.
  const double zt = 0.02, p = 1e-6;
  double w[2];
  int k = 0;
  for (int n : {16, 32}) {
    SectionProperties s = section();
    s.tension_z = zt;
    BeamSystem sys = testing::cantilever(s, 1.0, n);
    sys.point_load(n).force_dead = {p, 0.0, 0.0};
    sys.solve_steady(1);
    w[k++] = sys.displacement(n)[2];
  }
  EXPECT_NEAR(rich(w[0], w[1]) / (zt * p / 2.0), 1.0, 1e-5);
}

TEST(BeamOffsets, LoadAtAnOffsetTwistsTheSection) {
  // Uniform lift f (along z) applied 0.03 m behind the reference axis (offset y = -0.03 in B):
  // torque per length (T d) x f = (0, -0.03, 0) x (0, 0, f) = -0.03 f about x; tip twist
  // -0.03 f L^2 / (2 GJ); the follower version gives the same to first order.
  const double f = 1e-3, d = -0.03;
  for (bool follower : {false, true}) {
    double tw[2];
    int k = 0;
    for (int n : {16, 32}) {
      BeamSystem sys = testing::cantilever(section(), 1.0, n);
      for (int i = 0; i < n; ++i) {
        DistributedLoad& l = sys.element_load(i);
        (follower ? l.force_follower : l.force_dead) = {0.0, 0.0, f};
        l.offset = {0.0, d, 0.0};
      }
      sys.solve_steady(1);
      tw[k++] = 4.0 * std::atan(0.25 * sys.rotation_parameters(n)[0]);
    }
    // Follower: the load turns with the (1e-3 rad) bending slope, a relative change ~1e-6.
    EXPECT_NEAR(rich(tw[0], tw[1]) / (d * f / (2.0 * 0.5)), 1.0, 1e-5) << "follower " << follower;
  }
}

}  // namespace
}  // namespace rw::beam
