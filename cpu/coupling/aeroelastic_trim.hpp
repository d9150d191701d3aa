#pragma once
// The initial trim Jacobian and the rotor response the trim controller sees.
//
// Estimate (quasi-steady blade element, uniform inflow, rigid blades, lift slope 2 pi):
//   dT/dtheta_0   = rho pi R^2 (Omega R)^2 sigma a / 6 (1 + 3/2 mu^2)
//   dMx/dtheta_1s = s N rho a c Omega^2 (R^4 - r_0^4) / 16      (s = sense: y_hub of the blade
//   dMy/dtheta_1c = -N rho a c Omega^2 (R^4 - r_0^4) / 16        at psi is s r sin psi)
// from the first-harmonic lift 1/2 rho (Omega r)^2 c a theta_1 of each blade acting at its
// position, averaged over the revolution; other entries zero. An elastic hingeless rotor answers
// cyclic with a phase lag this ignores: Broyden's update learns it from the revolutions flown,
// and the controller's step limit keeps the early, wrong steps small.
#include <Eigen/Dense>

#include "common/case_model.hpp"
#include "cpu/coupling/trim_controller.hpp"
#include "cpu/panel/rotor_solver.hpp"

namespace rw::coupling {

Eigen::Matrix3d estimated_trim_jacobian(const Case& c);

// Thrust and hub roll (Mx) and pitch (My) moments of mean rotor loads.
inline RotorResponse response_of(const panel::RotorLoads& mean) {
  return {mean.thrust, mean.moment.x, mean.moment.y};
}

}  // namespace rw::coupling
