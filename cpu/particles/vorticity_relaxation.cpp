#include "cpu/particles/vorticity_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/error.hpp"

namespace rw::particles {

RelaxationCounts relax_to_vorticity(ParticleEngine& engine, double factor) {
  if (!(factor >= 0.0 && factor <= 1.0))
    throw InputError("vorticity relaxation: the factor must lie in [0, 1]");
  RelaxationCounts out;
  if (factor == 0.0 || engine.count() == 0) return out;
  ParticleArrays cloud;
  engine.download(cloud);
  const std::size_t n = cloud.size();
  std::vector<Vec3> x(n), u(n);
  std::vector<double> g(9 * n);
  for (std::size_t k = 0; k < n; ++k) x[k] = cloud.position(k);
  engine.induced_velocity(x, u, g);
  std::vector<Vec3> omega(n);
  double largest = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    omega[k] = curl_of_gradient(&g[9 * k]);
    largest = std::max(largest, norm(omega[k]));
  }
  const double floor = kRelaxationOmegaFloor * largest;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = cloud.alpha(k);
    const double m = norm(a);
    const double w = norm(omega[k]);
    if (!(w > floor) || m == 0.0) continue;
    out.max_turn_rad =
        std::max(out.max_turn_rad, std::acos(std::clamp(dot(a, omega[k]) / (m * w), -1.0, 1.0)));
    const Vec3 r = relaxed_strength(a, omega[k], factor, floor);
    cloud.alpha_x[k] = static_cast<float>(r.x);
    cloud.alpha_y[k] = static_cast<float>(r.y);
    cloud.alpha_z[k] = static_cast<float>(r.z);
    ++out.relaxed;
  }
  engine.clear();
  engine.append(cloud.view());
  return out;
}

}  // namespace rw::particles
