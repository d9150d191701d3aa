// The coupling interface on the BO105 model blade: equilibrium of the root reactions with the
// applied and centrifugal loads, prescribed pitch as a rigid rotation with its rate, load
// interpolation that preserves the total force, and input errors that name the key.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/beam/bo105_blade.hpp"

namespace rw::beam {
namespace {

TEST(BladeStructure, RootReactionBalancesAppliedLoadWithoutRotation) {
  // Static, no rotation: the root force must cancel the total applied force exactly (equilibrium
  // holds at every Newton iterate to round-off; tolerance 1e-8 relative).
  BeamModel m = bo105_model(16);
  m.omega = 0.0;
  BladeStructure blade(m);
  // Linear lift between stations that do not coincide with the nodes: exact integral 60.8 N.
  const std::vector<double> r{0.5, 1.3, 1.95};
  std::vector<V3<double>> f{{0, 0, 20.0}, {0, 1.0, 40.0}, {0, 2.0, 50.0}}, mom(3),
      off(3, V3<double>{0, 0.005, 0});
  blade.set_section_loads(r, f, mom, off);
  blade.steady(2);
  const double fz = 0.5 * 0.8 * (20 + 40) + 0.5 * 0.65 * (40 + 50);
  const double fy = 0.5 * 0.8 * 1.0 + 0.5 * 0.65 * 3.0;
  EXPECT_NEAR(blade.root_force()[2], -fz, 1e-8 * fz);
  EXPECT_NEAR(blade.root_force()[1], -fy, 1e-8 * fz);
  EXPECT_GT(blade.deflection(2.0)[2], 0.0);  // flaps up under lift
}

TEST(BladeStructure, CentrifugalRootForceAtNominalSpeed) {
  // At 1050 rpm the radial root reaction is -int m Omega^2 x dr over the deformed blade. On the
  // straight coned line x = r cos(beta_p): F0 = m Omega^2 (R^2 - r0^2) / 2 cos(beta_p). The soft
  // EA (1.64e6 N, root strain 1.4 %) stretches the blade by u(r) = (m Omega^2 / 2 EA)
  // [R^2 (r - r0) - (r^3 - r0^3) / 3] cos^2(beta_p) (linear bar), adding m Omega^2 cos(beta_p)
  // int u dr = 0.66 %. Left out: the flap-down bending (in-plane radius up by < 1e-3) and
  // O(strain^2) (5e-5): tolerance 1e-3 relative.
  const BeamModel m = bo105_model(20);
  BladeStructure blade(m);
  blade.steady(5);
  const double om = m.omega, r0 = 0.44, R = 2.0, cb = std::cos(m.precone), mw2 = 0.948 * om * om;
  const double f0 = mw2 * (R * R - r0 * r0) / 2.0 * cb;
  const double int_u =
      mw2 / (2 * 1.64e6) * cb * cb *
      (R * R * (R - r0) * (R - r0) / 2.0 -
       ((std::pow(R, 4) - std::pow(r0, 4)) / 12.0 - r0 * r0 * r0 * (R - r0) / 3.0));
  const double expected = f0 + mw2 * cb * int_u;
  EXPECT_NEAR(-blade.root_force()[0] / expected, 1.0, 1e-3);
  // Precone with centrifugal force and no lift: the blade bends down towards the rotor plane.
  EXPECT_LT(blade.deflection(2.0)[2], 0.0);
}

TEST(BladeStructure, PitchRampIsARigidRotationWithItsRate) {
  // No loads, no rotation, no inertia (a massless blade follows its root quasi-statically, so a
  // ramp from rest excites no torsional vibration): a pitch ramp at 0.5 rad/s turns every section
  // rigidly about the coned reference line: orientation R_span(theta) b(r) to the Newton tolerance
  // (1e-8) and angular velocity 0.5 rad/s along the span. The rate comes from BDF2 on the
  // parameters c = 4 tan(theta / 4), which are not linear in time: truncation (dt^2 / 3) |c'''|
  // stays below 2e-5 of the rate up to 3.5 rad at dt = 0.025 s (observed 7e-6): tolerance 5e-5.
  // The ramp goes to 3.5 rad, past pi: the free nodes' parameters are
  // rescaled during the run while the prescribed root stays on its chart, which exercises the
  // chart matching inside the elements, in the histories and in the readers.
  BeamModel m = bo105_model(10);
  m.omega = 0.0;
  for (SectionProperties& s : m.sections) s.mass = s.I11 = s.I22 = s.I33 = 0.0;
  BladeStructure blade(m);
  blade.steady(1);
  const double rate = 0.5, dt = 0.025;
  const V3<double> span{std::cos(m.precone), 0.0, std::sin(m.precone)};
  for (int k = 1; k <= 140; ++k) {
    blade.set_pitch(rate * k * dt);
    blade.advance(dt);
    if (k % 35 != 0) continue;
    const double theta = rate * k * dt;
    for (double r : {0.44, 1.2, 1.73, 2.0}) {
      const M3<double> expect =
          mul(wm::rotation_matrix(wm::from_axis_angle(span, theta)),
              mul_dd(rotation_y(-m.precone), rotation_x(-4.0 * deg * (r - 0.44))));
      const M3<double> got = blade.rotation(r);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(got[i][j], expect[i][j], 1e-8) << "r " << r << " theta " << theta;
      const V3<double> w = blade.angular_velocity(r);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(w[c], rate * span[c], 5e-5 * rate) << "r " << r;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(blade.velocity(r)[c], 0.0, 1e-8);
    }
  }
  // The tip parameters were indeed rescaled (|c| <= 4 although the angle is 3.5 rad > pi).
  EXPECT_LE(wm::norm(blade.system().rotation_parameters(10)), 4.0);
}

TEST(BladeStructure, BadInputNamesTheKey) {
  BeamModel m = bo105_model(10);
  m.r = {0.44, 1.2, 1.1};
  m.sections.resize(3, m.sections[0]);
  m.twist.clear();
  try {
    BladeStructure b(m);
    FAIL() << "no error";
  } catch (const rw::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 'r'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("BO105"), std::string::npos) << e.what();
  }
  m = bo105_model(10);
  m.sections[1].EI2 = -1.0;
  try {
    BladeStructure b(m);
    FAIL() << "no error";
  } catch (const rw::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sections[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("EI_flap"), std::string::npos) << e.what();
  }
  BladeStructure ok(bo105_model(4));
  EXPECT_THROW(ok.deflection(2.5), rw::InputError);
}

}  // namespace
}  // namespace rw::beam
