#pragma once
// Plain serial double-precision Biot-Savart sums written straight from the textbook formulas
// (Winckelmans & Leonard 1993; ../DESIGN formulas): the full velocity gradient tensor with the
// Levi-Civita term spelled out and the stretching as its contraction with alpha. It shares no code
// with the fast kernels (common/vortex_kernels.hpp), so the tests that compare them check the
// algebra of the fast path (factored constants, accumulated sums) as well as its arithmetic.
#include <cstddef>
#include <vector>

#include "common/particle_types.hpp"
#include "common/vec3.hpp"

namespace rw::particles::reference {

struct Particle {
  Vec3 x;        // m
  Vec3 alpha;    // m^3/s
  double sigma;  // m
};

struct VelocityGradient {
  Vec3 u;          // m/s
  double g[3][3];  // du_i/dx_j, 1/s
};

// f(|r|^2) and f'(|r|^2) = df/d(|r|^2) of the regularised kernel.
void kernel_f(Kernel kernel, double r2, double sigma, double& f, double& fprime);

// Velocity and gradient at x induced by all particles (in their order, serially).
VelocityGradient induced(Kernel kernel, const std::vector<Particle>& particles, const Vec3& x);

// d(alpha)/dt = alpha_j du_i/dx_j (classical) or alpha_j du_j/dx_i (transposed); 0 for none.
Vec3 stretching(Stretching scheme, const Vec3& alpha, const VelocityGradient& vg);

// Converts host arrays into the reference's particles.
std::vector<Particle> from_arrays(const ParticleArrays& a);

}  // namespace rw::particles::reference
