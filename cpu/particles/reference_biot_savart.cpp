#include "cpu/particles/reference_biot_savart.hpp"

#include <cmath>
#include <numbers>

namespace rw::particles::reference {

void kernel_f(Kernel kernel, double r2, double sigma, double& f, double& fprime) {
  const double s2 = sigma * sigma;
  if (kernel == Kernel::winckelmans_leonard) {
    // f = (r^2 + 5/2 s^2) / (r^2 + s^2)^(5/2); f' = -(3/2 r^2 + 21/4 s^2) / (r^2 + s^2)^(7/2).
    f = (r2 + 2.5 * s2) / std::pow(r2 + s2, 2.5);
    fprime = -(1.5 * r2 + 5.25 * s2) / std::pow(r2 + s2, 3.5);
    return;
  }
  // Gaussian: f = [erf(rho/sqrt2) - sqrt(2/pi) rho exp(-rho^2/2)] / r^3. Below rho = 0.01 the
  // bracket cancels to ~1e-6 relative digits in double, so there take the first two Taylor terms
  // (truncation ~ rho^4 / 56 relative < 2e-10).
  const double c = std::sqrt(2.0 / std::numbers::pi);
  const double r = std::sqrt(r2);
  const double rho = r / sigma;
  if (rho < 1e-2) {
    const double rho2 = rho * rho;
    f = c / (s2 * sigma) * (1.0 / 3.0 - rho2 / 10.0);
    fprime = c / (s2 * s2 * sigma) * (-1.0 / 10.0 + rho2 / 28.0);
    return;
  }
  f = (std::erf(rho / std::sqrt(2.0)) - c * rho * std::exp(-0.5 * rho * rho)) / (r2 * r);
  // d f / d(r^2) = (1 / 2r) df/dr, df/dr = c rho^2 exp(-rho^2/2) / (sigma r^3) - 3 f / r.
  const double dfdr = c * rho * rho * std::exp(-0.5 * rho * rho) / (sigma * r2 * r) - 3.0 * f / r;
  fprime = dfdr / (2.0 * r);
}

VelocityGradient induced(Kernel kernel, const std::vector<Particle>& particles, const Vec3& x) {
  VelocityGradient out{};
  const double k = -1.0 / (4.0 * std::numbers::pi);
  for (const Particle& p : particles) {
    const Vec3 r = x - p.x;
    double f, fp;
    kernel_f(kernel, norm2(r), p.sigma, f, fp);
    const Vec3 c = cross(r, p.alpha);
    out.u += k * f * c;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double eps_term = 0.0;  // eps_ijl alpha_l
        for (int l = 0; l < 3; ++l) {
          const int e = (i - j) * (j - l) * (l - i) / 2;  // Levi-Civita symbol for 0..2
          eps_term += e * p.alpha[l];
        }
        out.g[i][j] += k * (2.0 * fp * r[j] * c[i] + f * eps_term);
      }
    }
  }
  return out;
}

Vec3 stretching(Stretching scheme, const Vec3& alpha, const VelocityGradient& vg) {
  Vec3 d;
  if (scheme == Stretching::none) return d;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      d[i] += alpha[j] * (scheme == Stretching::classical ? vg.g[i][j] : vg.g[j][i]);
    }
  }
  return d;
}

std::vector<Particle> from_arrays(const ParticleArrays& a) {
  std::vector<Particle> p(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) p[i] = {a.position(i), a.alpha(i), a.sigma[i]};
  return p;
}

}  // namespace rw::particles::reference
