#pragma once
// Far field of a cluster of vortex particles, for the tree code: the cluster's Biot-Savart sum
// expanded about a centre c to dipole order. Written once for the host and a device.
//
// The velocity of particles alpha_p at x_p is the curl of the vector potential
//   psi(x) = (1/4pi) sum_p alpha_p G(|x - x_p|^2),   u = curl psi,
// G the kernel's stream function: 1/|r| singular, (|r|^2 + 3/2 s^2) / (|r|^2 + s^2)^(3/2) for
// Winckelmans-Leonard (W&L 1993, eq. 24; s the core). With R = x - c and d_p = x_p - c, the Taylor
// series of G(R - d_p) gives to first order
//   psi_l = (1/4pi) [ A_l G(R) - M_jl d_j G(R) ],   A = sum alpha_p,   M_jl = sum d_pj alpha_pl.
// G is radial, so its derivatives take three functions of |R|^2 (each is 2 d/d|R|^2 of the one
// before): g1 = 2 G', g2 = 2 g1', g3 = 2 g2':
//   d_j G = g1 R_j,  d_m d_j G = g1 delta_mj + g2 R_m R_j,
//   d_q d_m d_j G = g2 (delta_mj R_q + delta_qm R_j + delta_qj R_m) + g3 R_m R_j R_q.
// Curl and gradient of psi, worked out:
//   P = g1 A - g2 (R.M),   (R.M)_n = R_j M_jn,   m_i = eps_imn M_mn,
//   u_i       = (1/4pi) [ (R x P)_i - g1 m_i ]
//   du_i/dx_q = (1/4pi) [ eps_iqn P_n + R_q (R x Q)_i - g2 (R x M_q)_i - g2 R_q m_i ],
//   Q = g2 A - g3 (R.M),   M_q the row (M_q1, M_q2, M_q3).
// g1 = -f, the kernel's velocity factor (u = -(1/4pi) f r x alpha), and g2 = 3 fp in the scaling
// of vortex_kernels.hpp. A cluster's cores differ: the expansion takes one core for all (an
// |alpha|-weighted mean square), and the Winckelmans-Leonard kernel depends on the core only at
// O(s^4 / |R|^4), so the difference is small where the tree uses it (particle_tree.hpp).
// The first neglected term is O(radius^2 / |R|^2) of the monopole's scale for a cluster of that
// radius: the tree's opening angle theta = radius / distance sets the error.
#include <cmath>

#include "common/host_device.hpp"
#include "common/vec3.hpp"
#include "common/vortex_kernels.hpp"

namespace rw::particles {

// g1, g2, g3 of the header at |R|^2 = r2: singular for s2 = 0, else Winckelmans-Leonard with core
// s = sqrt(s2). With D = r2 + s2:
//   g1 = -(D + 3/2 s2) / D^(5/2),  g2 = 3 (D + 5/2 s2) / D^(7/2),  g3 = -15 (D + 7/2 s2) / D^(9/2).
// (Out-parameters and scalars, as wl_factors': inside an `omp simd` loop a struct passed around
// is kept in memory and the loop is left scalar.)
template <class T>
RW_HD void wl_radial_terms(T r2, T s2, T& g1, T& g2, T& g3) {
  const T D = r2 + s2;
  const T i2 = T(1) / D;
  const T i1 = std::sqrt(i2);
  const T i5 = i2 * i2 * i1;
  const T i7 = i5 * i2;
  g1 = -(D + T(1.5) * s2) * i5;
  g2 = T(3) * (D + T(2.5) * s2) * i7;
  g3 = T(-15) * (D + T(3.5) * s2) * (i7 * i2);
}

// Monopole and first moments of a cluster about its centre; M[j] is the row j of M_jl = sum
// d_pj alpha_pl (position index j, strength index l).
template <class T>
struct ClusterMoments {
  Vec3T<T> A{};
  Vec3T<T> M[3] = {};
};

// Adds particle (position d relative to the centre, strength alpha) to the moments.
template <class T>
RW_HD void add_to_moments(const Vec3T<T>& d, const Vec3T<T>& alpha, ClusterMoments<T>& m) {
  m.A += alpha;
  for (int j = 0; j < 3; ++j) m.M[j] += d[j] * alpha;
}

// Adds a child's moments, taken about its centre, to a parent's about a centre `shift` = child
// centre - parent centre away: M' = M + shift (x) A.
template <class T>
RW_HD void add_shifted_moments(const ClusterMoments<T>& child, const Vec3T<T>& shift,
                               ClusterMoments<T>& parent) {
  parent.A += child.A;
  for (int j = 0; j < 3; ++j) parent.M[j] += child.M[j] + shift[j] * child.A;
}

// du_i/dx_q as rows: x = grad u_x, y = grad u_y, z = grad u_z.
template <class T>
struct Jacobian3T {
  Vec3T<T> x, y, z;
};

// The moments' rows come as values (M0, M1, M2), and the arithmetic is by components: inside an
// `omp simd` loop over clusters, vector operators (which modify a copy through *this) make the
// compiler keep their operands in memory and leave the loop scalar.

// Velocity at R = x - c (m/s for A in m^3/s) with the radial terms g1, g2 at |R|^2.
template <class T>
RW_HD Vec3T<T> multipole_velocity(const Vec3T<T> R, const Vec3T<T> A, const Vec3T<T> M0,
                                  const Vec3T<T> M1, const Vec3T<T> M2, T g1, T g2) {
  const T RMx = R.x * M0.x + R.y * M1.x + R.z * M2.x;
  const T RMy = R.x * M0.y + R.y * M1.y + R.z * M2.y;
  const T RMz = R.x * M0.z + R.y * M1.z + R.z * M2.z;
  const T Px = g1 * A.x - g2 * RMx, Py = g1 * A.y - g2 * RMy, Pz = g1 * A.z - g2 * RMz;
  const T mx = M1.z - M2.y, my = M2.x - M0.z, mz = M0.y - M1.x;
  const T k = T(kInvFourPi);
  return {k * (R.y * Pz - R.z * Py - g1 * mx), k * (R.z * Px - R.x * Pz - g1 * my),
          k * (R.x * Py - R.y * Px - g1 * mz)};
}

// The velocity's gradient at R = x - c.
template <class T>
RW_HD Jacobian3T<T> multipole_velocity_gradient(const Vec3T<T> R, const Vec3T<T> A,
                                                const Vec3T<T> M0, const Vec3T<T> M1,
                                                const Vec3T<T> M2, T g1, T g2, T g3) {
  const T RMx = R.x * M0.x + R.y * M1.x + R.z * M2.x;
  const T RMy = R.x * M0.y + R.y * M1.y + R.z * M2.y;
  const T RMz = R.x * M0.z + R.y * M1.z + R.z * M2.z;
  const T Px = g1 * A.x - g2 * RMx, Py = g1 * A.y - g2 * RMy, Pz = g1 * A.z - g2 * RMz;
  const T mx = M1.z - M2.y, my = M2.x - M0.z, mz = M0.y - M1.x;
  // entry (i, q) = eps_iqn P_n + R_q W_i - g2 (R x M_q)_i,  W = R x Q - g2 m
  const T Qx = g2 * A.x - g3 * RMx, Qy = g2 * A.y - g3 * RMy, Qz = g2 * A.z - g3 * RMz;
  const T Wx = R.y * Qz - R.z * Qy - g2 * mx;
  const T Wy = R.z * Qx - R.x * Qz - g2 * my;
  const T Wz = R.x * Qy - R.y * Qx - g2 * mz;
  const Vec3T<T> V0 = cross(R, M0), V1 = cross(R, M1), V2 = cross(R, M2);
  const T k = T(kInvFourPi);
  return {{k * (R.x * Wx - g2 * V0.x), k * (Pz + R.y * Wx - g2 * V1.x),
           k * (-Py + R.z * Wx - g2 * V2.x)},
          {k * (-Pz + R.x * Wy - g2 * V0.y), k * (R.y * Wy - g2 * V1.y),
           k * (Px + R.z * Wy - g2 * V2.y)},
          {k * (Py + R.x * Wz - g2 * V0.z), k * (-Px + R.y * Wz - g2 * V1.z),
           k * (R.z * Wz - g2 * V2.z)}};
}

}  // namespace rw::particles
