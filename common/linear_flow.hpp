#pragma once
// Velocity and gradient of a linear background flow held at its boundary values outside a box,
// u(x) = u0 + L c(x) with c(x) the nearest point of the box [lo, hi] to x (particle_fields.hpp,
// LinearFlow). Both backends evaluate it here. Where a coordinate is clamped the flow does not
// change along it, so that column of the gradient is zero.
#include "common/host_device.hpp"

namespace rw::particles {

// T is the arithmetic of the caller (double on the host, float on the device).
template <class T>
RW_HD void linear_flow_at(const T u0[3], const T L[9], const T lo[3], const T hi[3], const T p[3],
                          T u[3], T grad[9]) {
  T c[3];
  bool inside[3];
#pragma unroll
  for (int j = 0; j < 3; ++j) {
    inside[j] = p[j] >= lo[j] && p[j] <= hi[j];
    c[j] = p[j] < lo[j] ? lo[j] : (p[j] > hi[j] ? hi[j] : p[j]);
  }
#pragma unroll
  for (int r = 0; r < 3; ++r) {
    u[r] = u0[r] + L[3 * r] * c[0] + L[3 * r + 1] * c[1] + L[3 * r + 2] * c[2];
#pragma unroll
    for (int j = 0; j < 3; ++j) grad[3 * r + j] = inside[j] ? L[3 * r + j] : T(0);
  }
}

}  // namespace rw::particles
