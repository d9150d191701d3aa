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
  if (!(den > T(0))) return Vec3T<T>{};
  const T f = (n1 + n2) / (T(4) * T(3.14159265358979323846) * den);
  return c * f;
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

// Velocity (returned) and its gradient grad[3 i + j] = du_i/dp_j, ADDED into grad after scaling
// by `scale`, of the same regularised segment (absolute core), differentiated analytically:
// u = K c with c = r1 x r2 and K = (|r1| + |r2|) / (4 pi D), D = P (P + r1.r2) + core^2 |r0|^2 / 2,
// P = |r1| |r2|:  dc/dp_j = r0 x e_j,  dK/dp = [(r1/|r1| + r2/|r2|) D - (|r1| + |r2|) dD/dp] /
// (4 pi D^2),  dD/dp = dP/dp (2 P + r1.r2) + P (r1 + r2),  dP/dp = |r2| r1/|r1| + |r1| r2/|r2|.
// Points at a segment end (|r1| or |r2| = 0) give zero, like the velocity.
inline constexpr int kSegmentGradientFlops = 110;
template <class T>
RW_HD Vec3T<T> segment_velocity_gradient_core(const Vec3T<T>& p, const Vec3T<T>& a,
                                              const Vec3T<T>& b, T core, T scale, T* grad) {
  const Vec3T<T> r1 = p - a;
  const Vec3T<T> r2 = p - b;
  const Vec3T<T> r0 = b - a;
  const T n1 = sqrt(dot(r1, r1));
  const T n2 = sqrt(dot(r2, r2));
  if (!(n1 > T(0)) || !(n2 > T(0))) return Vec3T<T>{};
  const Vec3T<T> c = cross(r1, r2);
  const T P = n1 * n2, d12 = dot(r1, r2);
  const T D = P * (P + d12) + T(0.5) * core * core * dot(r0, r0);
  if (!(D > T(0))) return Vec3T<T>{};
  const T inv4pi = T(1) / (T(4) * T(3.14159265358979323846));
  const T K = (n1 + n2) * inv4pi / D;
  const Vec3T<T> u1 = r1 / n1, u2 = r2 / n2;
  const Vec3T<T> dP = u1 * n2 + u2 * n1;
  const Vec3T<T> dD = dP * (T(2) * P + d12) + (r1 + r2) * P;
  const Vec3T<T> dK = ((u1 + u2) * D - dD * (n1 + n2)) * (inv4pi / (D * D));
  for (int j = 0; j < 3; ++j) {
    Vec3T<T> e{};
    e[j] = T(1);
    const Vec3T<T> dc = cross(r0, e);
    for (int i = 0; i < 3; ++i) grad[3 * i + j] += scale * (K * dc[i] + c[i] * dK[j]);
  }
  return c * (K * scale);
}

}  // namespace rw
