#pragma once
// Farassat's Formulation 1A for one source sample (one panel, one compact element) at its
// retarded time, in the frame where the fluid is at rest. Sources:
//   F. Farassat and G. P. Succi, Vertica 7(4), 1983 (derivation);
//   K. S. Brentner and F. Farassat, AIAA J. 36(8), 1998, eqs. (5)-(6) with the impenetrable
//   surface (u = v); the paper's eqs. (5) and (6). The paper's eq. (6) prints only the second
//   thickness integral; the first one, rho0 (v_n_dot + v_n(dot)) / (r (1 - M_r)^2), is part of
//   Formulation 1A (Brentner & Farassat eq. 5) and is included here.
// The quadrupole term is not included (surface sources only).
//
// Notation: rvec = x - y (observer minus source) at emission, r = |rvec|, rhat = rvec / r,
// M = v / c, M_r = M . rhat, M_r_dot = (a . rhat) / c (Farassat's dM_i/dtau rhat_i).
#include "common/host_device.hpp"
#include "common/units.hpp"
#include "common/vec3.hpp"

namespace rw::acoustics {

struct EmissionGeometry {
  double r_m;           // |x - y|
  Vec3 rhat;            // unit vector from source to observer
  double one_minus_mr;  // 1 - M_r, Doppler factor
  double mr;            // M_r
  double mr_dot_1_s;    // (a . rhat) / c
  double m2;            // |M|^2
};

// r_m = |rvec| when the caller knows it (the delay gives r = c (t - tau)), saving a square root.
RW_HD EmissionGeometry emission_geometry(const Vec3& rvec, double r_m, const Vec3& v, const Vec3& a,
                                         double c) {
  EmissionGeometry g{};
  const double inv_c = 1.0 / c;
  g.r_m = r_m;
  g.rhat = rvec * (1.0 / r_m);
  g.mr = dot(v, g.rhat) * inv_c;
  g.one_minus_mr = 1.0 - g.mr;
  g.mr_dot_1_s = dot(a, g.rhat) * inv_c;
  g.m2 = dot(v, v) * (inv_c * inv_c);
  return g;
}

RW_HD EmissionGeometry emission_geometry(const Vec3& rvec, const Vec3& v, const Vec3& a, double c) {
  return emission_geometry(rvec, norm(rvec), v, a, c);
}

// Thickness term of one surface element with source strength q = rho0 v_n dS (kg/s) and its
// source-time rate q_dot (kg/s^2), v_n the normal velocity relative to the fluid (Brentner &
// Farassat 1998 eq. 5, thickness part):
//   4 pi p_T = q_dot / (r (1-M_r)^2) + q (r M_r_dot + c (M_r - M^2)) / (r^2 (1-M_r)^3).
RW_HD double f1a_thickness_pa(const EmissionGeometry& g, double q, double q_dot, double c) {
  const double inv_rd = 1.0 / (g.r_m * g.one_minus_mr);
  const double inv_rd2 = inv_rd / g.one_minus_mr;  // 1 / (r (1-M_r)^2)
  const double t1 = q_dot * inv_rd2;
  const double t2 = q * (g.r_m * g.mr_dot_1_s + c * (g.mr - g.m2)) * inv_rd2 * inv_rd;
  return (t1 + t2) * (1.0 / (4.0 * pi));
}

// Loading term of one element carrying the force F (N) on the fluid and its rate F_dot (N/s)
// (the paper's eq. 5 with l dS = F):
//   4 pi p_L = F_dot.rhat / (c r (1-M_r)^2) + (F_r - F.M) / (r^2 (1-M_r)^2)
//              + F_r (r M_r_dot + c (M_r - M^2)) / (c r^2 (1-M_r)^3).
RW_HD double f1a_loading_pa(const EmissionGeometry& g, const Vec3& v, const Vec3& force,
                            const Vec3& force_dot, double c) {
  const double inv_c = 1.0 / c;
  const double fr = dot(force, g.rhat);
  const double fm = dot(force, v) * inv_c;
  const double inv_rd = 1.0 / (g.r_m * g.one_minus_mr);
  const double inv_rd2 = inv_rd / g.one_minus_mr;  // 1 / (r (1-M_r)^2)
  const double inv_r = g.one_minus_mr * inv_rd;
  const double t1 = dot(force_dot, g.rhat) * inv_c * inv_rd2;
  const double t2 = (fr - fm) * inv_r * inv_rd2;
  const double t3 = fr * (g.r_m * g.mr_dot_1_s + c * (g.mr - g.m2)) * inv_c * inv_rd2 * inv_rd;
  return (t1 + t2 + t3) * (1.0 / (4.0 * pi));
}

// Thickness noise of a compact body of volume V (m^3), the limit of the thickness integral for
// a body small against the wavelength: the fluid it displaces acts as a point source of volume
// flux, p_T = rho0 V d^2/dt^2 [ 1 / (4 pi r |1 - M_r|) ]_ret (Farassat & Succi 1983; the compact
// thickness model of ANOPP2 and PSU-WOPWOP for lines of sections). With the Doppler-weighted
// distance g = r (1 - M_r) = r - rvec.v / c and d/dt = (r / g) d/dtau (observer fixed at x):
//   g_dot  = -rhat.v + (v^2 - rvec.a) / c,
//   g_ddot = (v^2 - (rhat.v)^2) / r - rhat.a + (3 v.a - rvec.j) / c,
//   d^2(1/g)/dt^2 = (r / g) [ 3 r g_dot^2 / g^4 - (r_dot g_dot + r g_ddot) / g^3 ], r_dot =
//   -rhat.v.
// Needs the jerk j = da/dtau of the source point.
RW_HD double compact_thickness_pa(const Vec3& rvec, const Vec3& v, const Vec3& a, const Vec3& j,
                                  double volume_m3, double rho0, double c) {
  const double r = norm(rvec);
  const Vec3 rhat = rvec / r;
  const double rv = dot(rhat, v);
  const double v2 = dot(v, v);
  const double g = r - dot(rvec, v) / c;
  const double g_dot = -rv + (v2 - dot(rvec, a)) / c;
  const double g_ddot = (v2 - rv * rv) / r - dot(rhat, a) + (3.0 * dot(v, a) - dot(rvec, j)) / c;
  const double r_dot = -rv;
  const double g2 = g * g;
  const double d2 =
      (r / g) * (3.0 * r * g_dot * g_dot / (g2 * g2) - (r_dot * g_dot + r * g_ddot) / (g2 * g));
  return rho0 * volume_m3 * d2 / (4.0 * pi);
}

}  // namespace rw::acoustics
