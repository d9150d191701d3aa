#pragma once
// Test inputs: fresh random clouds and vortex rings discretised by particles.
#include <cmath>
#include <numbers>
#include <random>

#include "common/particle_types.hpp"

namespace rw::particles::test {

inline Vec3 random_point(std::mt19937& rng, double half_width) {
  std::uniform_real_distribution<double> u(-half_width, half_width);
  return {u(rng), u(rng), u(rng)};
}

// n particles in the cube [-1, 1]^3 m, strengths uniform in [-1, 1]^3 * 1e-2 m^3/s, cores
// uniform in [sigma_lo, sigma_hi] m.
inline ParticleArrays random_cloud(std::mt19937& rng, std::size_t n, double sigma_lo,
                                   double sigma_hi) {
  std::uniform_real_distribution<double> s(sigma_lo, sigma_hi);
  ParticleArrays a;
  a.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = random_point(rng, 1.0);
    const Vec3 al = random_point(rng, 1e-2);
    a.push_back(x, al, s(rng), int(i % 7), 0.0);
  }
  return a;
}

// A ring of radius R (m) and circulation gamma (m^2/s) in the plane z = z0, axis +z (it moves
// towards +z for gamma > 0), as n equally spaced particles of strength gamma * h along the
// tangent, h = 2 pi R / n, all with core sigma.
inline void add_ring(ParticleArrays& a, double R, double gamma, double sigma, std::size_t n,
                     double z0, int tag) {
  const double h = 2.0 * std::numbers::pi * R / double(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double th = 2.0 * std::numbers::pi * double(i) / double(n);
    a.push_back({R * std::cos(th), R * std::sin(th), z0},
                {-gamma * h * std::sin(th), gamma * h * std::cos(th), 0.0}, sigma, tag, 0.0);
  }
}

}  // namespace rw::particles::test
