#pragma once
// The initial trim Jacobian and the rotor response the trim controller sees.
//
// Estimate (quasi-steady blade element, uniform inflow, lift slope 2 pi, advance ratio mu):
//   dT/dtheta_0 = rho pi R^2 (Omega R)^2 sigma a / 6 (1 + 3/2 mu^2),
//   dT/dtheta_1s = rho pi R^2 (Omega R)^2 sigma a mu / 4
// (C_T = sigma a / 2 (theta_0 (1/3 + mu^2 / 2) + mu theta_1s / 2 + ...)), and for the hub moments
// the blades' first flap mode as an equivalent rigid blade hinged at the beam's clamp e, on a
// spring that gives it the mode's rotating frequency nu (per rev): the offset-hinge,
// spring-restrained blade of Johnson's Helicopter Theory. With the flap inertia
// I = int m (r - e)^2 dr over the beam, and over the lifting span the pitch arm
// A = int r^2 (r - e) dr and the flap-rate arm B = int r (r - e)^2 dr, the hover flap harmonics
// obey, with P = nu^2 - 1, G_A = rho a c A / (2 I) and G_B = rho a c B / (2 I):
//   P beta_1c + G_B beta_1s = G_A theta_1c,   P beta_1s - G_B beta_1c = G_A theta_1s
// and the hub carries N/2 I Omega^2 P (s beta_1s, -beta_1c) (the spring's moment and the hinge
// shear's about the centre). So, with M = N rho a c Omega^2 A / 4 and D = P^2 + G_B^2,
//   dMx/dtheta_1c =  s M P G_B / D,   dMx/dtheta_1s = s M P^2 / D
//   dMy/dtheta_1c = -M P^2 / D,       dMy/dtheta_1s =   M P G_B / D
// (s = sense: y_hub of the blade at psi is s r sin psi). Collective in edgewise flight lifts the
// advancing side more, (Omega r + mu Omega R sin psi)^2 theta_0 holding 2 mu Omega^2 R r theta_0
// sin psi: a theta_1s forcing on the arm A_0 = 2 mu R int r (r - e) dr, so
//   dM/dtheta_0 = (A_0 / A) dM/dtheta_1s.
// Without a flap frequency the blades are rigid (P -> infinity, e = 0): M straight across, 90 deg
// from the pitch. The HART II blade (clamped at 0.22 R, nu 1.29 on the case's beam) answers with
// 0.45 of that, 50 deg round. Left out: the wake's feedback (the inflow lowers dT/dtheta_0), the
// advance ratio's terms in the flap equations and the coning's; Broyden's update learns them from
// the revolutions flown, and the controller's step limit keeps the early steps small.
#include <Eigen/Dense>

#include "common/case_model.hpp"
#include "cpu/coupling/trim_controller.hpp"
#include "cpu/panel/rotor_solver.hpp"

namespace rw::coupling {

// flap_frequency: rad/s of the blades' lowest flap mode in rotation; 0 for rigid blades.
Eigen::Matrix3d estimated_trim_jacobian(const Case& c, double flap_frequency = 0.0);
// Flap inertia of one blade's beam about its clamp, kg m^2 (0 without a structure).
double flap_inertia(const Case& c);

// Thrust and hub roll (Mx) and pitch (My) moments of mean rotor loads.
inline RotorResponse response_of(const panel::RotorLoads& mean) {
  return {mean.thrust, mean.moment.x, mean.moment.y};
}

}  // namespace rw::coupling
