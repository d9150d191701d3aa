#pragma once
// Ready-made external velocity fields for the particle engine (ParticleEngine::set_external_field).
// Host-only declarations; each backend provides its implementation (CUDA one from gpu/particles,
// or an rw::Error when the CUDA backend is not built).
#include <array>
#include <limits>
#include <memory>

#include "common/backend.hpp"
#include "common/linear_flow.hpp"
#include "common/particle_engine.hpp"

namespace rw::particles {

// Linear background flow u(x) = u0 + L x (m/s), gradient du_i/dx_j = L[i][j] (1/s), constant in
// time: solid-body rotation, pure strain, shear. Used to verify the integrators and the external
// field path against closed-form trajectories, and as a background flow. Outside the box
// [clamp_lo, clamp_hi] (m; unbounded by default) it holds the value of the box's nearest point
// (common/linear_flow.hpp): an inflow distribution over the rotor disc carried on past its edge.
struct LinearFlow {
  Vec3 u0_m_s;
  std::array<std::array<double, 3>, 3> gradient_1_s{};
  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  Vec3 clamp_lo{-kUnbounded, -kUnbounded, -kUnbounded},
      clamp_hi{kUnbounded, kUnbounded, kUnbounded};
};

template <class T>
FlatLinearFlow<T> flatten(const LinearFlow& f) {
  FlatLinearFlow<T> a;
  for (int r = 0; r < 3; ++r) {
    a.u0[r] = T(f.u0_m_s[r]);
    a.lo[r] = T(f.clamp_lo[r]);
    a.hi[r] = T(f.clamp_hi[r]);
    for (int c = 0; c < 3; ++c) a.L[3 * r + c] = T(f.gradient_1_s[r][c]);
  }
  return a;
}

std::unique_ptr<ExternalField> make_linear_field(Backend backend, const LinearFlow& flow);
std::unique_ptr<ExternalField> make_cpu_linear_field(const LinearFlow& flow);
std::unique_ptr<ExternalField> make_cuda_linear_field(const LinearFlow& flow);

}  // namespace rw::particles
