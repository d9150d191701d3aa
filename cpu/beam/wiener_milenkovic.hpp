#pragma once
// Wiener-Milenkovic rotation parameters c = 4 tan(phi/4) n (rotation by phi about the unit axis n).
// They are rational in c (no trigonometry inside the residual), regular up to phi = 2 pi and, once
// rescaled past phi = pi, describe any rotation with |c| <= 4. Formulas: Bauchau, Flexible
// Multibody Dynamics (Springer 2011); Yu & Blair, GEBT, Comput. Phys. Commun. 183
// (2012). All matrices are active rotations: a vector v turns into R(c) v.
#include <cmath>

#include "cpu/beam/small_matrix.hpp"

namespace rw::beam::wm {

// R(c) = [(c0^2 - c.c) I + 2 c c^T + 2 c0 c~] / (4 - c0)^2 with c0 = 2 - c.c / 8.
template <class S>
M3<S> rotation_matrix(const V3<S>& c) {
  const S cc = dot(c, c);
  const S c0 = 2.0 - cc * 0.125;
  const S den = 4.0 - c0;
  const S inv = 1.0 / (den * den);
  const S diag = (c0 * c0 - cc) * inv;
  const S two_inv = 2.0 * inv;
  const S k = c0 * two_inv;
  M3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = two_inv * c[i] * c[j];
  for (int i = 0; i < 3; ++i) r[i][i] += diag;
  r[0][1] -= k * c[2];
  r[0][2] += k * c[1];
  r[1][0] += k * c[2];
  r[1][2] -= k * c[0];
  r[2][0] -= k * c[1];
  r[2][1] += k * c[0];
  return r;
}

// Tangent operators: axial(R^T dR) = Qm(c) dc (rate seen in the rotated, material frame) and
// axial(dR R^T) = Qs(c) dc (spatial); Q = 2 [c0 I -/+ c~ + c c^T / 4] / (4 - c0)^2. Derived from
// the unit quaternion q0 = c0 / (4 - c0), q = c / (4 - c0) and omega_material = 2 (q0 q' - q0' q -
// q x q').
template <class S>
M3<S> tangent(const V3<S>& c, double sign_of_skew) {
  const S cc = dot(c, c);
  const S c0 = 2.0 - cc * 0.125;
  const S den = 4.0 - c0;
  const S two_inv = 2.0 / (den * den);
  const S k = sign_of_skew * two_inv;
  M3<S> q;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q[i][j] = 0.25 * two_inv * c[i] * c[j];
  for (int i = 0; i < 3; ++i) q[i][i] += c0 * two_inv;
  q[0][1] -= k * c[2];
  q[0][2] += k * c[1];
  q[1][0] += k * c[2];
  q[1][2] -= k * c[0];
  q[2][0] -= k * c[1];
  q[2][1] += k * c[0];
  return q;
}
template <class S>
M3<S> tangent_material(const V3<S>& c) {
  return tangent(c, -1.0);
}
template <class S>
M3<S> tangent_spatial(const V3<S>& c) {
  return tangent(c, 1.0);
}

// The same rotation in the other chart: phi -> phi - 2 pi sign, c -> -16 c / (c.c). Used to rescale
// parameters past |c| = 4 (phi = pi) and to bring two neighbouring values onto one chart.
template <class S>
V3<S> other_chart(const V3<S>& c) {
  const S f = -16.0 / dot(c, c);
  return {c[0] * f, c[1] * f, c[2] * f};
}

inline double norm(const V3<double>& c) { return std::sqrt(dot(c, c)); }

// c for a rotation by phi [rad] about the unit vector n.
inline V3<double> from_axis_angle(const V3<double>& n, double phi) {
  const double t = 4.0 * std::tan(0.25 * phi);
  return {t * n[0], t * n[1], t * n[2]};
}

// Rotation angle in [0, 2 pi) of the parameters c.
inline double angle(const V3<double>& c) { return 4.0 * std::atan(0.25 * norm(c)); }

// Parameters with |c| <= 4 for a proper rotation matrix (via the unit quaternion, Shepperd's
// method).
V3<double> from_matrix(const M3<double>& r);

}  // namespace rw::beam::wm
