#pragma once
// Ready-made external velocity fields for the particle engine (ParticleEngine::set_external_field).
// Host-only declarations; each backend provides its implementation (CUDA one from gpu/particles,
// or an rw::Error when the CUDA backend is not built).
#include <array>
#include <memory>

#include "common/backend.hpp"
#include "common/particle_engine.hpp"

namespace rw::particles {

// Linear background flow u(x) = u0 + L x (m/s), gradient du_i/dx_j = L[i][j] (1/s), constant in
// time: solid-body rotation, pure strain, shear. Used to verify the integrators and the external
// field path against closed-form trajectories, and as a background flow.
struct LinearFlow {
  Vec3 u0_m_s;
  std::array<std::array<double, 3>, 3> gradient_1_s{};
};

std::unique_ptr<ExternalField> make_linear_field(Backend backend, const LinearFlow& flow);
std::unique_ptr<ExternalField> make_cpu_linear_field(const LinearFlow& flow);
std::unique_ptr<ExternalField> make_cuda_linear_field(const LinearFlow& flow);

}  // namespace rw::particles
