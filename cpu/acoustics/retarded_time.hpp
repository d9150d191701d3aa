#pragma once
// Exact propagation delay from a source sample to an observer moving uniformly through a fluid at
// rest, and its wind-tunnel counterpart in closed form (Garrick triangle).
#include "common/host_device.hpp"
#include "common/vec3.hpp"

namespace rw::acoustics {

// Observer at x(t) = x_at_tau + v_obs (t - tau), source sample at y emitted at tau (medium frame).
// Solves |x(tau + s) - y| = c s for the delay s >= 0: with d = x_at_tau - y,
//   (c^2 - |v|^2) s^2 - 2 (d.v) s - |d|^2 = 0,
//   s = [ d.v + sqrt((d.v)^2 + (c^2 - |v|^2) |d|^2) ] / (c^2 - |v|^2),
// the only non-negative root for a subsonic observer (|v| < c). Evaluated in the conjugate form
// s = |d|^2 / [ sqrt(...) - d.v ]: no cancellation when the observer recedes from the source
// (d.v < 0, where the textbook form subtracts nearly equal numbers), and exactly |d|/c for an
// observer at rest.
RW_HD double emission_delay_s(const Vec3& d, const Vec3& v_obs, double c) {
  const double dv = dot(d, v_obs);
  const double d2 = dot(d, d);
  const double a = c * c - dot(v_obs, v_obs);
  const double root = std::sqrt(dv * dv + a * d2);
  return d2 / (root - dv);
}

// Wind-tunnel frame closed form (hub and observer fixed, flow U along +x, M = U/c,
// beta^2 = 1 - M^2, r = x - y(tau) in tunnel coordinates):
//   c (t - tau) = [ -M r_x + sqrt(r_x^2 + beta^2 (r_y^2 + r_z^2)) ] / beta^2.
// Kept as an independent expression: tests compare it with emission_delay_s.
inline double wind_tunnel_delay_s(const Vec3& r_tunnel, double flow_speed_m_s, double c) {
  const double m = flow_speed_m_s / c;
  const double b2 = 1.0 - m * m;
  const double rad =
      std::sqrt(r_tunnel.x * r_tunnel.x + b2 * (r_tunnel.y * r_tunnel.y + r_tunnel.z * r_tunnel.z));
  return (-m * r_tunnel.x + rad) / (b2 * c);
}

}  // namespace rw::acoustics
