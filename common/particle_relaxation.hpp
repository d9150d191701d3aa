#pragma once
// Pedrizzetti's relaxation of a particle strength towards the vorticity of its own field
// (Pedrizzetti 1992; Winckelmans 1995; Alvarez & Ning 2022, FLOWVPM), per particle, for the host
// and the device alike:
//   alpha <- (1 - f) alpha + f |alpha| omega / |omega|,
// which never lengthens it (f = 1 keeps |alpha|; 0 < f < 1 shortens it by at most the factor
// cos(turn / 2), second order in the turn).
// Why: a particle set's strengths need not be the vorticity their velocity field has; the
// difference (the field's divergence) is not convected consistently and, under the transposed
// stretching term, grows until single particles are stretched far beyond any physical filament
// (the inner wake of long hover runs: particles 1000 times stronger than any released). Realigning
// removes that part a little every step and leaves a consistent field (alpha parallel to omega)
// unchanged.
#include "common/host_device.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

// Particles whose field has almost no vorticity keep their strength: below this fraction of the
// largest |omega| of the set its direction is round-off.
inline constexpr double kRelaxationOmegaFloor = 1e-12;

// curl u from a velocity gradient g[3 i + j] = du_i / dx_j (the layout of
// ParticleEngine::induced_velocity and of the engines' gradient arrays).
template <class T>
RW_HD Vec3T<T> curl_of_gradient(const T* g) {
  return Vec3T<T>{g[7] - g[5], g[2] - g[6], g[3] - g[1]};
}

// The strength alpha relaxed by factor f in [0, 1] towards omega; alpha itself when
// |omega| <= omega_floor or alpha = 0.
template <class T>
RW_HD Vec3T<T> relaxed_strength(const Vec3T<T>& alpha, const Vec3T<T>& omega, T factor,
                                T omega_floor) {
  const T w = norm(omega);
  const T m = norm(alpha);
  if (!(w > omega_floor) || m == T(0)) return alpha;
  return alpha * (T(1) - factor) + omega * (factor * m / w);
}

}  // namespace rw::particles
