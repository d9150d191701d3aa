#include "cpu/coupling/trim_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rw::coupling {
namespace {

// A nonlinear, cross-coupled stand-in for a hingeless rotor in forward flight: thrust grows with
// collective and lateral cyclic, and the hub moments respond to both cyclics with an azimuthal
// phase lag (the flap response of a stiff blade lags the pitch input by less than 90 deg).
RotorResponse model(const TrimControls& c) {
  const double lag = 0.35;  // rad
  const double t = 6.0e4 * c.collective + 4.0e5 * c.collective * c.collective - 8.0e3 * c.cyclic_sin;
  const double roll = 9.0e3 * (std::cos(lag) * c.cyclic_sin + std::sin(lag) * c.cyclic_cos) +
                      1.5e3 * c.collective;
  const double pitch = 9.0e3 * (std::cos(lag) * c.cyclic_cos - std::sin(lag) * c.cyclic_sin) +
                       2.0e4 * c.cyclic_cos * c.cyclic_cos;
  return {t, roll, pitch};
}

TEST(TrimController, ReachesTargetWithAPoorStartingJacobian) {
  const RotorResponse target{3300.0, 0.0, 0.0};
  // The starting Jacobian ignores the cross coupling and the quadratic term, and is 40 % low.
  Eigen::Matrix3d j0 = Eigen::Matrix3d::Zero();
  j0(0, 0) = 0.6 * 6.0e4;
  j0(1, 2) = 0.6 * 9.0e3;
  j0(2, 1) = 0.6 * 9.0e3;
  TrimController trim(target, {0.02, 0.0, 0.0}, j0, 1e-3, 3300.0 * 2.0);
  TrimControls c = trim.controls();
  int evaluations = 0;
  while (!trim.converged() && evaluations < 25) {
    c = trim.update(model(c));
    ++evaluations;
  }
  ASSERT_TRUE(trim.converged()) << "after " << evaluations << " evaluations";
  const RotorResponse r = model(trim.controls());
  EXPECT_LT(std::abs(r.thrust - 3300.0) / 3300.0, 1e-3);
  EXPECT_LT(std::abs(r.roll_moment), 1e-3 * 6600.0);
  EXPECT_LT(std::abs(r.pitch_moment), 1e-3 * 6600.0);
  EXPECT_LE(evaluations, 15);  // Broyden should need far fewer revolutions than a fixed Jacobian
  EXPECT_EQ(trim.history().size(), std::size_t(evaluations));
}

TEST(TrimController, StepsAreLimited) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity() * 1.0;  // absurdly soft rotor: huge raw step
  TrimController trim({3300.0, 0.0, 0.0}, {}, j, 1e-3, 6600.0, 0.01);
  const TrimControls next = trim.update({0.0, 0.0, 0.0});
  EXPECT_NEAR(std::abs(next.collective), 0.01, 1e-12);
}

}  // namespace
}  // namespace rw::coupling
