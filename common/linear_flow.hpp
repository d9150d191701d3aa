#pragma once
// Velocity and gradient of a linear background flow held at its boundary values outside a box,
// u(x) = u0 + L c(x) with c(x) the nearest point of the box [lo, hi] to x (particle_fields.hpp,
// LinearFlow). Both backends evaluate it here. Where a coordinate is clamped the flow does not
// change along it, so that column of the gradient is zero.
#include "common/host_device.hpp"

namespace rw::particles {

// The flow as plain arrays in the caller's arithmetic (double on the host, float on the device),
// L row-major.
template <class T>
struct FlatLinearFlow {
  T u0[3], L[9], lo[3], hi[3];
};

template <class T>
RW_HD void linear_flow_at(const FlatLinearFlow<T>& f, const T p[3], T u[3], T grad[9]) {
  T c[3];
  bool inside[3];
#pragma unroll
  for (int j = 0; j < 3; ++j) {
    inside[j] = p[j] >= f.lo[j] && p[j] <= f.hi[j];
    c[j] = p[j] < f.lo[j] ? f.lo[j] : (p[j] > f.hi[j] ? f.hi[j] : p[j]);
  }
#pragma unroll
  for (int r = 0; r < 3; ++r) {
    u[r] = f.u0[r] + f.L[3 * r] * c[0] + f.L[3 * r + 1] * c[1] + f.L[3 * r + 2] * c[2];
#pragma unroll
    for (int j = 0; j < 3; ++j) grad[3 * r + j] = inside[j] ? f.L[3 * r + j] : T(0);
  }
}

}  // namespace rw::particles
