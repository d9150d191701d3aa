#pragma once
// Velocity and velocity gradient induced at one target by a list of regularised vortex segments
// (blade rings, near-wake strip, pending wake lines), the per-target loop shared by the OpenMP
// backend and the CUDA kernel. The core of each pair is max(segment core, target core): a
// particle carries its core sigma into the evaluation so that a particle passing through a blade
// sees a velocity bounded by ~Gamma / sigma (issue: particles near the surface stay bounded).
//
// The gradient is the analytic derivative of the regularised law (vortex_segment.hpp), checked
// against central differences in the tests.
#include "common/host_device.hpp"
#include "common/vec3.hpp"
#include "common/vortex_segment.hpp"

namespace rw {

// Segments as structure of arrays: a (3), b (3), circulation (m^2/s), core radius (m).
struct SegmentArrays {
  const double* ax;
  const double* ay;
  const double* az;
  const double* bx;
  const double* by;
  const double* bz;
  const double* gamma;
  const double* core;
  int count;
};

// The core of a segment-target pair: the larger of the two (see above).
RW_HD double pair_core(double segment_core, double target_core) {
  return segment_core > target_core ? segment_core : target_core;
}

RW_HD Vec3 segments_velocity_at(const SegmentArrays& s, const Vec3& p, double target_core) {
  Vec3 u{};
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{s.ax[k], s.ay[k], s.az[k]}, b{s.bx[k], s.by[k], s.bz[k]};
    u += segment_velocity_core(p, a, b, pair_core(s.core[k], target_core)) * s.gamma[k];
  }
  return u;
}

// Velocity and gradient (grad[3 i + j] = du_i/dx_j), analytic (vortex_segment.hpp).
RW_HD Vec3 segments_velocity_gradient_at(const SegmentArrays& s, const Vec3& p, double target_core,
                                         double* grad) {
  for (int k = 0; k < 9; ++k) grad[k] = 0.0;
  Vec3 u{};
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{s.ax[k], s.ay[k], s.az[k]}, b{s.bx[k], s.by[k], s.bz[k]};
    u += segment_velocity_gradient_core(p, a, b, pair_core(s.core[k], target_core), s.gamma[k],
                                        grad);
  }
  return u;
}

// The same gradient by central differences of the velocity with step h = 1e-3 of the target
// core (truncation O((h / core)^2) = 1e-6 relative): the check of the analytic form in the tests.
RW_HD Vec3 segments_velocity_gradient_fd(const SegmentArrays& s, const Vec3& p, double target_core,
                                         double* grad) {
  const double h = 1e-3 * (target_core > 0.0 ? target_core : 1e-6);
  for (int j = 0; j < 3; ++j) {
    Vec3 dp{};
    dp[j] = h;
    const Vec3 up = segments_velocity_at(s, p + dp, target_core);
    const Vec3 um = segments_velocity_at(s, p - dp, target_core);
    for (int i = 0; i < 3; ++i) grad[3 * i + j] = (up[i] - um[i]) / (2.0 * h);
  }
  return segments_velocity_at(s, p, target_core);
}

}  // namespace rw
