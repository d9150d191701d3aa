#pragma once
// Diagnostics of particle arrays in host memory, summed serially in double precision in the
// particles' order, so that repeated runs give identical sums (used by the CPU engine and tests).
#include "common/particle_types.hpp"

namespace rw::particles::cpu {

ParticleDiagnostics host_diagnostics(const ParticleArraysView& p);

// Adds E/rho = sum u_p . (x_p x alpha_p) for given induced velocities at the particles.
double kinetic_energy(const ParticleArraysView& p, const float* u, const float* v, const float* w);

}  // namespace rw::particles::cpu
