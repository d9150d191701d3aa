#include "cpu/panel/momentum_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rw::panel {

Vec3 glauert_inflow(double thrust, double rho, double area, const Vec3& v, const Vec3& n_in) {
  if (!(thrust > 0.0) || !(rho > 0.0) || !(area > 0.0)) return Vec3{};
  const Vec3 n = n_in / norm(n_in);
  const double vn = dot(v, n);
  const double vt2 = norm2(v - n * vn);
  // T / (2 rho A) = v_i |V - v_i n|: bisection on the bracket [0, hi]. In the vortex-ring state
  // (slow descent) the right side is not monotonic and this is one of its roots.
  const double target = thrust / (2.0 * rho * area);
  auto g = [&](double vi) { return vi * std::sqrt(vt2 + (vn - vi) * (vn - vi)); };
  double lo = 0.0, hi = std::sqrt(target) + std::abs(vn) + 1.0;
  while (g(hi) < target) hi *= 2.0;
  for (int k = 0; k < 100 && hi - lo > 1e-12 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < target ? lo : hi) = mid;
  }
  return n * (-0.5 * (lo + hi));
}

LinearInflow drees_inflow(double thrust, double rho, double area, const Vec3& v, const Vec3& n_in,
                          double tip_speed) {
  LinearInflow f;
  f.v0_m_s = norm(glauert_inflow(thrust, rho, area, v, n_in));
  if (!(tip_speed > 0.0)) return f;
  const Vec3 n = n_in / norm(n_in);
  const double vn = dot(v, n);
  const double mu = norm(v - n * vn) / tip_speed;
  const double lambda = (f.v0_m_s - vn) / tip_speed;
  const double chi = std::min(std::atan2(mu, lambda), 0.5 * std::numbers::pi);
  // (1 - cos chi) / sin chi = tan(chi / 2), finite in hover; mu^2 / sin chi = mu |(mu, lambda)|
  // below 90 deg.
  const double mu2_over_sin = chi < 0.5 * std::numbers::pi ? mu * std::hypot(mu, lambda) : mu * mu;
  f.kx = 4.0 / 3.0 * (std::tan(0.5 * chi) - 1.8 * mu2_over_sin);
  f.ky = -2.0 * mu;
  return f;
}

particles::LinearFlow hub_frame_inflow(const LinearInflow& d, double R, int sense) {
  particles::LinearFlow f;
  f.u0_m_s = Vec3{0.0, 0.0, -d.v0_m_s};
  f.gradient_1_s[2][0] = -d.v0_m_s * d.kx / R;
  f.gradient_1_s[2][1] = -d.v0_m_s * d.ky * sense / R;
  f.clamp_lo = Vec3{-R, -R, -particles::LinearFlow::kUnbounded};
  f.clamp_hi = Vec3{R, R, particles::LinearFlow::kUnbounded};
  return f;
}

}  // namespace rw::panel
