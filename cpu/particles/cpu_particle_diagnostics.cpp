#include <algorithm>
#include <cmath>

#include "cpu/particles/host_diagnostics.hpp"

namespace rw::particles::cpu {

ParticleDiagnostics host_diagnostics(const ParticleArraysView& p) {
  ParticleDiagnostics d;
  d.count = p.count;
  for (std::size_t i = 0; i < p.count; ++i) {
    const Vec3 x{p.x[i], p.y[i], p.z[i]};
    const Vec3 a{p.alpha_x[i], p.alpha_y[i], p.alpha_z[i]};
    const double s = p.sigma[i];
    if (!std::isfinite(x.x + x.y + x.z + a.x + a.y + a.z + s)) {
      ++d.non_finite;
      continue;
    }
    const Vec3 xa = cross(x, a);
    d.total_vorticity += a;
    d.linear_impulse += 0.5 * xa;
    d.angular_impulse += (1.0 / 3.0) * cross(x, xa);
    d.enstrophy_proxy += norm2(a) / (s * s * s);
    d.max_alpha = std::max(d.max_alpha, norm(a));
    d.max_distance = std::max(d.max_distance, norm(x));
  }
  return d;
}

double kinetic_energy(const ParticleArraysView& p, const float* u, const float* v, const float* w) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    const Vec3 x{p.x[i], p.y[i], p.z[i]};
    const Vec3 a{p.alpha_x[i], p.alpha_y[i], p.alpha_z[i]};
    e += dot(Vec3{u[i], v[i], w[i]}, cross(x, a));
  }
  return e;
}

}  // namespace rw::particles::cpu
