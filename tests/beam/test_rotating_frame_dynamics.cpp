// Rotating-frame inertia in the time domain against an exact rigid-body answer. A free, stiff
// beam starts at rest in a frame a that spins at w about z: inertially it spins at w about its own
// centre of mass x_c (z is a principal axis) while x_c moves on a straight line at w x x_c. Seen
// in frame a every material point follows
//   x(t) = R_z(-w t) (x_c + (w x x_c) t) + (x0 - x_c),
// a large motion (1.5 m in 0.5 s here) produced only by the centrifugal and Coriolis terms.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/beam/beam_test_helpers.hpp"

namespace rw::beam {
namespace {

TEST(BeamRotatingFrame, FreeBeamFollowsTheRigidBodySolution) {
  SectionProperties s;
  s.EA = s.GA2 = s.GA3 = 1e6;
  s.GJ = s.EI2 = s.EI3 = 1e4;
  s.mass = 1.0;
  s.I11 = 2e-3;
  s.I22 = s.I33 = 1e-3;
  const int n = 8;
  BeamSystem sys(straight_beam({1.0, 0.0, 0.0}, identity3(), 1.0, n, s));  // from x = 1 to 2 m
  const double w = 2.0;
  sys.set_frame_rotation({0.0, 0.0, w});
  sys.start_dynamics();
  const double xc = 1.5;
  // BDF2 with w dt = 2e-3: phase error ~(w dt)^2 w t / 3 ~ 1e-6 rad; the spin stress
  // (m w^2 L^2 / 8 = 0.5 N, strain 5e-7) and the vibration it starts are below 1e-6 m; the startup
  // Euler step adds O(dt^2): tolerance 2e-5 m on positions of order 2 m.
  const double dt = 1e-3;
  for (int k = 1; k <= 500; ++k) {
    sys.step(dt);
    if (k % 100 != 0) continue;
    const double t = k * dt, c = std::cos(w * t), sn = std::sin(w * t);
    for (int j = 0; j <= n; ++j) {
      const double x0 = 1.0 + static_cast<double>(j) / n;
      // R_z(-w t) applied to (xc, w xc t, 0), plus the body offset (x0 - xc, 0, 0).
      const double ex = c * xc + sn * w * xc * t + (x0 - xc);
      const double ey = -sn * xc + c * w * xc * t;
      const V3<double> u = sys.displacement(j);
      EXPECT_NEAR(x0 + u[0], ex, 2e-5) << "node " << j << " t " << t;
      EXPECT_NEAR(u[1], ey, 2e-5) << "node " << j << " t " << t;
      EXPECT_NEAR(u[2], 0.0, 1e-9);
      // The sections keep their orientation in frame a (the body spins with the frame).
      EXPECT_LT(wm::norm(sys.rotation_parameters(j)), 2e-5);
    }
  }
}

}  // namespace
}  // namespace rw::beam
