// The trim's starting Jacobian against the coupled rotor's own response to collective and cyclic
// pitch.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"
#include "cpu/coupling/aeroelastic_trim.hpp"
#include "cpu/coupling/coupled_run.hpp"
#include "reduced_case.hpp"

namespace rw::coupling {
namespace {

using test::fresh_dir;
using test::reduced_hart2;

struct Response {
  double thrust;  // N
  // Hub roll and pitch moments as one complex number, Mx + i My: a response to theta_1s (or,
  // turned by -90 deg, to theta_1c) is then a magnitude and a phase from the rigid blade's
  // direction.
  std::complex<double> moment;
};

Response response(const Case& c, const char* name) {
  const CoupledRunSummary r = run_coupled(c, Backend::cpu, fresh_dir(name));
  EXPECT_TRUE(r.divergence.empty()) << r.divergence;
  return {r.thrust_N, {r.hub_moment_N_m[0], r.hub_moment_N_m[1]}};
}

TEST(TrimJacobian, RigidBladesGiveTheBladeElementMomentStraightAcross) {
  const Case c = reduced_hart2(1.0);
  const double R = c.rotor.radius, r0 = c.rotor.root_cutout, e = c.rotor.hinge_offset;
  const double lift =
      c.rotor.blades * c.operating.density * 2.0 * pi * 0.121 * std::pow(c.operating.omega, 2);
  // Rigid: the lift moment about the centre, N rho a c Omega^2 int r^3 dr / 4.
  const double m = lift * (std::pow(R, 4) - std::pow(r0, 4)) / 16.0;
  const Eigen::Matrix3d rigid = estimated_trim_jacobian(c);
  EXPECT_NEAR(rigid(1, 2), m, 1e-12 * m);
  EXPECT_NEAR(rigid(2, 1), -m, 1e-12 * m);
  EXPECT_EQ(rigid(1, 1), 0.0);
  EXPECT_EQ(rigid(2, 2), 0.0);
  // A very stiff blade on its clamp: the lift moment about the clamp, straight across.
  const double me =
      lift *
      ((std::pow(R, 4) - std::pow(r0, 4)) / 4.0 - e * (std::pow(R, 3) - std::pow(r0, 3)) / 3.0) /
      4.0;
  const Eigen::Matrix3d stiff = estimated_trim_jacobian(c, 1e3 * c.operating.omega);
  EXPECT_NEAR(stiff(1, 2), me, 1e-5 * me);
  EXPECT_NEAR(stiff(2, 1), -me, 1e-5 * me);
  EXPECT_NEAR(stiff(2, 2), 0.0, 1e-5 * me);
  // The flap inertia of the uniform beam about its clamp, m L^3 / 3.
  const double mass = c.rotor.structure->mass_per_length.front();
  EXPECT_NEAR(flap_inertia(c), mass * std::pow(R - e, 3) / 3.0, 1e-12);
}

// The reduced HART II rotor, untrimmed, in its prescribed wake (where the trim runs in the full
// case): the mean loads of the 4th revolution, once the flap transient of the ramp has died out
// (the mode is damped some 30 % of critical by the air). Steps of 0.5 deg.
Case untrimmed_reduced_hart2() {
  Case c = reduced_hart2(4.0);
  c.operating.trim.reset();
  c.acoustics.enabled = false;
  c.schedule.wake_start_revolution = 10.0;
  c.schedule.checkpoint_every_revolutions = 0.0;
  return c;
}
constexpr double kStepDeg = 0.5;

TEST(TrimJacobian, FlapEstimateFollowsTheCoupledRotorsHubMomentResponse) {
  const Case c = untrimmed_reduced_hart2();
  const double step = to_rad(kStepDeg);
  const std::complex<double> base = response(c, "jacobian_base").moment;
  Case cc = c, cs = c;
  cc.operating.pitch.cyclic_cos += step;
  cs.operating.pitch.cyclic_sin += step;
  const std::complex<double> i(0.0, 1.0);
  // s = +1 (counter-clockwise): theta_1s rolls the rigid rotor (+Mx), theta_1c pitches it (-My).
  ASSERT_FALSE(c.rotor.clockwise);
  const std::complex<double> to_sin = (response(cs, "jacobian_sin").moment - base) / step;
  const std::complex<double> to_cos = (response(cc, "jacobian_cos").moment - base) / step / (-i);

  const AeroelasticSolver solver(c, Backend::cpu);
  const Eigen::Matrix3d j = estimated_trim_jacobian(c, solver.flap_frequency());
  const std::complex<double> estimate(j(1, 2), j(2, 2));
  const double rigid = estimated_trim_jacobian(c)(1, 2);
  const auto deg = [](std::complex<double> z) { return to_deg(std::arg(z)); };
  std::printf(
      "flap mode %.3f/rev; N m/rad: estimate %.0f at %.1f deg (rigid %.0f at 0), coupled "
      "theta_1s %.0f at %.1f deg, theta_1c %.0f at %.1f deg\n",
      solver.flap_frequency() / c.operating.omega, std::abs(estimate), deg(estimate), rigid,
      std::abs(to_sin), deg(to_sin), std::abs(to_cos), deg(to_cos));
  // The estimate leaves out the wake's feedback on the cyclic lift, which lowers the response and
  // turns it back towards the pitch (measured: 0.81 and 0.82 of the estimate, 5 and 8 deg less):
  // within 30 % and 15 deg. The rigid blade's estimate is 2.2 times too large and 45 deg off.
  for (const std::complex<double> coupled : {to_sin, to_cos}) {
    EXPECT_NEAR(std::abs(coupled) / std::abs(estimate), 1.0, 0.3);
    EXPECT_NEAR(deg(coupled), deg(estimate), 15.0);
  }
}

// The advance ratio's terms (mu 0.15): thrust from lateral cyclic, and hub moments from collective,
// which lifts the advancing side more.
TEST(TrimJacobian, AdvanceRatioTermsFollowTheCoupledRotor) {
  const Case c = untrimmed_reduced_hart2();
  const double step = to_rad(kStepDeg);
  const Response base = response(c, "jacobian_mu_base");
  Case c0 = c, cs = c;
  c0.operating.pitch.collective += step;
  cs.operating.pitch.cyclic_sin += step;
  const Response collective = response(c0, "jacobian_mu_collective");
  const double thrust_to_sin = (response(cs, "jacobian_mu_sin").thrust - base.thrust) / step;
  const double thrust_to_collective = (collective.thrust - base.thrust) / step;
  const std::complex<double> moment_to_collective = (collective.moment - base.moment) / step;

  const AeroelasticSolver solver(c, Backend::cpu);
  const Eigen::Matrix3d j = estimated_trim_jacobian(c, solver.flap_frequency());
  const std::complex<double> estimate(j(1, 0), j(2, 0));
  const auto deg = [](std::complex<double> z) { return to_deg(std::arg(z)); };
  std::printf(
      "per rad: dT/dtheta_0 %.0f (estimate %.0f), dT/dtheta_1s %.0f (estimate %.0f); "
      "dM/dtheta_0 %.0f N m at %.1f deg (estimate %.0f at %.1f deg)\n",
      thrust_to_collective, j(0, 0), thrust_to_sin, j(0, 2), std::abs(moment_to_collective),
      deg(moment_to_collective), std::abs(estimate), deg(estimate));
  // Measured: the thrust 1.08 and 1.28 of the estimate's (the blade element's uniform inflow
  // leaves out how the wake's induced velocity varies over the disc), the moment from collective
  // 1.04 of it, 12 deg further round from the pitch. Within 20 %, 35 % and 30 %,
  // 15 deg; without the advance ratio's terms the estimate has none of them.
  EXPECT_NEAR(thrust_to_collective / j(0, 0), 1.0, 0.2);
  EXPECT_NEAR(thrust_to_sin / j(0, 2), 1.0, 0.35);
  EXPECT_NEAR(std::abs(moment_to_collective) / std::abs(estimate), 1.0, 0.3);
  EXPECT_NEAR(deg(moment_to_collective), deg(estimate), 15.0);
}

}  // namespace
}  // namespace rw::coupling
