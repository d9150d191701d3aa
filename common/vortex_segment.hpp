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

// Velocity at p induced by a segment from a to b with circulation 1 (right-hand rule along a->b).
// cutoff2 is the squared core relative to the segment length, (core / |b - a|)^2; 0 gives the
// singular Biot-Savart law (the result is set to zero exactly on the segment's line, where it is
// undefined).
template <class T>
RW_HD Vec3T<T> segment_velocity(const Vec3T<T>& p, const Vec3T<T>& a, const Vec3T<T>& b,
                                T cutoff2) {
  const Vec3T<T> r1 = p - a;
  const Vec3T<T> r2 = p - b;
  const Vec3T<T> r0 = b - a;
  const T n1 = sqrt(dot(r1, r1));
  const T n2 = sqrt(dot(r2, r2));
  const Vec3T<T> c = cross(r1, r2);
  const T l2 = dot(r0, r0);
  const T den = n1 * n2 * (n1 * n2 + dot(r1, r2)) + T(0.5) * cutoff2 * l2 * l2;
  // den vanishes only for p on the segment's line without cut-off, where c vanishes as well.
  if (!(den > T(0))) return Vec3T<T>{};
  const T f = (n1 + n2) / (T(4) * T(3.14159265358979323846) * den);
  return c * f;
}

// Same, with the core given as an absolute radius (m) instead of a fraction of the length:
// used where the segment is a wake element and the regularisation is set by a physical core size.
template <class T>
RW_HD Vec3T<T> segment_velocity_core(const Vec3T<T>& p, const Vec3T<T>& a, const Vec3T<T>& b,
                                     T core) {
  const Vec3T<T> r1 = p - a;
  const Vec3T<T> r2 = p - b;
  const Vec3T<T> r0 = b - a;
  const T n1 = sqrt(dot(r1, r1));
  const T n2 = sqrt(dot(r2, r2));
  const Vec3T<T> c = cross(r1, r2);
  const T den = n1 * n2 * (n1 * n2 + dot(r1, r2)) + T(0.5) * core * core * dot(r0, r0);
  if (!(den > T(0))) return Vec3T<T>{};
  const T f = (n1 + n2) / (T(4) * T(3.14159265358979323846) * den);
  return c * f;
}

}  // namespace rw
