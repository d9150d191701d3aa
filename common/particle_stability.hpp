#pragma once
// The smallest core a particle step can integrate. Inside a vortex core the stretching term turns
// every strength component across the axis at the fluid's rotation rate Omega = omega(0) / 2, so
// one explicit step sees the eigenvalues +-i Omega dt. A straight filament of circulation Gamma
// made of particles of core sigma has the centre vorticity omega(0) = c_k Gamma / sigma^2, c_k the
// line integral of the kernel's smoothing function zeta (Winckelmans-Leonard: 15/(8 pi) x 16/15 =
// 2/pi; Gaussian: 1/(2 pi)). The step stays bounded while Omega dt <= y_max, y_max the scheme's
// reach along the imaginary axis:
//   - third-order Runge-Kutta: sqrt(3), up to which it is stable
//     (|A(iy)|^2 = 1 - y^4/12 + y^6/36 <= 1);
//   - second order: none (|A(iy)|^2 = 1 + y^4/4); y_max = 0.53 keeps the growth of the turned
//     components below 1 % per step, and Euler (|A|^2 = 1 + y^2) 0.142 for the same 1 %.
// Hence sigma_min = sqrt(c_k Gamma dt / (2 y_max)). A released sheet rolls up into vortices as
// strong as the blade's largest bound circulation, so the release floors every new core at the
// sigma_min of that circulation. The floor falls as sqrt(dt): the wake still converges in dt to the
// panel-size cores.
//
// Stretching can later concentrate a particle past that limit: a filament stretched n times keeps
// its circulation but its particles drift n spacings apart, each with n times its strength, and
// the sheet no longer resolves it. An isolated particle turns the fluid at its centre at
// zeta(0) |alpha| / (2 sigma^3) (zeta(0) = 15/(8 pi) for Winckelmans-Leonard, (2 pi)^(-3/2) for
// the Gaussian), so the engine can grow such a core (ParticleOptions::limit_cores_to_step) to
// sigma^3 = zeta(0) |alpha| dt / (2 y_max): strength, position, total vorticity and impulse stay,
// the energy the step could not resolve is spread out (a local, stability-limited core spreading).
#include <cmath>

#include "common/host_device.hpp"
#include "common/particle_types.hpp"

namespace rw::particles {

constexpr double filament_centre_vorticity(Kernel k) {
  return k == Kernel::gaussian ? 0.15915494309189535 : 0.63661977236758134;  // 1/(2 pi), 2/pi
}

constexpr double imaginary_axis_reach(Integrator i) {
  switch (i) {
    case Integrator::euler:
      return 0.142;
    case Integrator::rk2_midpoint:
    case Integrator::heun:
      return 0.53;
    case Integrator::rk3_williamson:
      return 1.7320508075688772;
  }
  return 0.0;
}

constexpr double particle_centre_vorticity(Kernel k) {
  return k == Kernel::gaussian ? 0.063493635934240969 : 0.59683103659460751;  // zeta(0)
}

// sigma_min (m) for vortices of circulation |gamma| (m^2/s) stepped by dt (s).
inline double stable_core(double gamma, double dt, Kernel k, Integrator i) {
  return std::sqrt(filament_centre_vorticity(k) * std::abs(gamma) * dt /
                   (2.0 * imaginary_axis_reach(i)));
}

// q (s) of the core limit sigma^3 >= q |alpha| for steps of dt.
inline double core_limit_coefficient(double dt, Kernel k, Integrator i) {
  return particle_centre_vorticity(k) * dt / (2.0 * imaginary_axis_reach(i));
}

// The core of a particle of strength alpha after the limit of coefficient q: sigma, or larger.
RW_HD float step_limited_core(float sigma, float ax, float ay, float az, float q) {
  const float need = q * sqrtf(ax * ax + ay * ay + az * az);
  return sigma * sigma * sigma >= need ? sigma : cbrtf(need);
}

}  // namespace rw::particles
