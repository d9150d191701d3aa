#pragma once
// Velocity induced by a straight vortex segment of unit circulation (Biot-Savart law for a finite
// segment, Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed., eq. 10.115), with the cut-off
// cut-off regularisation of van Garrel (ECN-C--03-079, 2003, sec. 5.2): the singular denominator
// |r1||r2|(|r1||r2| + r1.r2) gets (1/2) core^2 |r0|^2 added. At distance h from the middle of a
// long segment the denominator is ~|r0|^2 h^2 / 2, so the result is Gamma h / (2 pi (h^2 +
// core^2)): an algebraic (Scully-type) core of radius `core`, bounded on the segment and on its
// extension, with the far field unchanged to relative O(core^2 / d^2). One source of truth for the
// OpenMP loops and the CUDA kernels.
#include "common/host_device.hpp"
#include "common/vec3.hpp"

namespace rw {

// Flops per segment-point evaluation of segment_velocity (for throughput figures): 3 subtractions
// x 3, two norms (2 x 6), cross (9), dot (5), the rational factor (~12) and the scaling (3).
inline constexpr int kSegmentVelocityFlops = 50;

// v where ok, else 0: the select that stands in for an early return in the branch-free pair forms.
template <class T>
RW_HD T zero_unless(bool ok, T v) {
  return ok ? v : T(0);
}
template <class T>
RW_HD Vec3T<T> zero_unless(bool ok, const Vec3T<T>& v) {
  return Vec3T<T>{zero_unless(ok, v.x), zero_unless(ok, v.y), zero_unless(ok, v.z)};
}

// Velocity at p induced by a segment from a to b with circulation 1 (right-hand rule along a->b),
// regularised by an absolute squared core radius core2 (m^2); 0 gives the singular Biot-Savart law
// (the result is set to zero exactly on the segment's line, where it is undefined).
template <class T>
RW_HD Vec3T<T> segment_velocity_core2(const Vec3T<T>& p, const Vec3T<T>& a, const Vec3T<T>& b,
                                      T core2) {
  const Vec3T<T> r1 = p - a;
  const Vec3T<T> r2 = p - b;
  const Vec3T<T> r0 = b - a;
  const T n1 = sqrt(dot(r1, r1));
  const T n2 = sqrt(dot(r2, r2));
  const Vec3T<T> c = cross(r1, r2);
  const T den = n1 * n2 * (n1 * n2 + dot(r1, r2)) + T(0.5) * core2 * dot(r0, r0);
  // den vanishes only for p on the segment's line without cut-off, where c vanishes as well.
  // Selects instead of an early return, so that loops over segments vectorise: the denominator
  // becomes 1 where the result is discarded (no inf or NaN is formed), and the result is selected
  // rather than scaled by 0 (a NaN input still gives 0, as the early return did).
  const bool ok = den > T(0);
  const T f = (n1 + n2) / (T(4) * T(3.14159265358979323846) * (ok ? den : T(1)));
  return zero_unless(ok, c * f);
}

// Same, cutoff2 being the squared core relative to the segment length, (core / |b - a|)^2.
template <class T>
RW_HD Vec3T<T> segment_velocity(const Vec3T<T>& p, const Vec3T<T>& a, const Vec3T<T>& b,
                                T cutoff2) {
  return segment_velocity_core2(p, a, b, cutoff2 * dot(b - a, b - a));
}

// Same, with the core given as an absolute radius (m): used where the segment is a wake element
// and the regularisation is set by a physical core size.
template <class T>
RW_HD Vec3T<T> segment_velocity_core(const Vec3T<T>& p, const Vec3T<T>& a, const Vec3T<T>& b,
                                     T core) {
  return segment_velocity_core2(p, a, b, core * core);
}

// Velocity and gradient of one segment at one point: u, and the rows du_i/dp_j of the gradient
// (gx = du_x/dp, gy = du_y/dp, gz = du_z/dp). Named members rather than an array, so that a pair
// evaluated in a vectorised loop stays in registers.
template <class T>
struct SegmentFieldT {
  Vec3T<T> u, gx, gy, gz;
};

// Velocity and its gradient, both scaled by `scale`, of the same regularised segment (absolute
// core), differentiated analytically:
// u = K c with c = r1 x r2 and K = (|r1| + |r2|) / (4 pi D), D = P (P + r1.r2) + core^2 |r0|^2 / 2,
// P = |r1| |r2|:  dc/dp_j = r0 x e_j,  dK/dp = [(r1/|r1| + r2/|r2|) D - (|r1| + |r2|) dD/dp] /
// (4 pi D^2),  dD/dp = dP/dp (2 P + r1.r2) + P (r1 + r2),  dP/dp = |r2| r1/|r1| + |r1| r2/|r2|.
// Points at a segment end (|r1| or |r2| = 0), and on its line without a core (D = 0), give zero,
// like the velocity. Branch-free (selects, no early return) so that the CPU's loops over segments
// vectorise.
inline constexpr int kSegmentGradientFlops = 110;
template <class T>
RW_HD SegmentFieldT<T> segment_velocity_gradient_pair(const Vec3T<T>& p, const Vec3T<T>& a,
                                                      const Vec3T<T>& b, T core, T scale) {
  const Vec3T<T> r1 = p - a;
  const Vec3T<T> r2 = p - b;
  const Vec3T<T> r0 = b - a;
  const T n1 = sqrt(dot(r1, r1));
  const T n2 = sqrt(dot(r2, r2));
  const Vec3T<T> c = cross(r1, r2);
  const T P = n1 * n2, d12 = dot(r1, r2);
  const T D = P * (P + d12) + T(0.5) * core * core * dot(r0, r0);
  const bool ok = (n1 > T(0)) & (n2 > T(0)) & (D > T(0));
  // Where the pair gives zero the divisors become 1, so the discarded lanes form no inf or NaN;
  // the outputs are selected rather than scaled by 0, so a NaN input still gives 0.
  const T q1 = ok ? n1 : T(1), q2 = ok ? n2 : T(1), Dq = ok ? D : T(1);
  const T inv4pi = T(1) / (T(4) * T(3.14159265358979323846));
  const T K = (n1 + n2) * inv4pi / Dq;
  const Vec3T<T> u1 = r1 / q1, u2 = r2 / q2;
  const Vec3T<T> dP = u1 * n2 + u2 * n1;
  const Vec3T<T> dD = dP * (T(2) * P + d12) + (r1 + r2) * P;
  const Vec3T<T> dK = ((u1 + u2) * D - dD * (n1 + n2)) * (inv4pi / (Dq * Dq));
  // du_i/dp_j = K (r0 x e_j)_i + c_i dK_j with (r0 x e_j)_i = eps_ikj r0_k: the diagonal has no
  // K term, the off-diagonal ones are +-K r0_k.
  SegmentFieldT<T> f;
  f.u = zero_unless(ok, c * (K * scale));
  f.gx =
      zero_unless(ok, Vec3T<T>{c.x * dK.x, c.x * dK.y - K * r0.z, c.x * dK.z + K * r0.y} * scale);
  f.gy =
      zero_unless(ok, Vec3T<T>{c.y * dK.x + K * r0.z, c.y * dK.y, c.y * dK.z - K * r0.x} * scale);
  f.gz =
      zero_unless(ok, Vec3T<T>{c.z * dK.x - K * r0.y, c.z * dK.y + K * r0.x, c.z * dK.z} * scale);
  return f;
}

// The same pair, velocity returned and gradient grad[3 i + j] = du_i/dp_j ADDED into grad (the
// per-target loops' form).
template <class T>
RW_HD Vec3T<T> segment_velocity_gradient_core(const Vec3T<T>& p, const Vec3T<T>& a,
                                              const Vec3T<T>& b, T core, T scale, T* grad) {
  const SegmentFieldT<T> f = segment_velocity_gradient_pair(p, a, b, core, scale);
  for (int j = 0; j < 3; ++j) {
    grad[j] += f.gx[j];
    grad[3 + j] += f.gy[j];
    grad[6 + j] += f.gz[j];
  }
  return f.u;
}

}  // namespace rw
