#pragma once
// Velocity induced by a quadrilateral vortex ring of unit circulation (Katz & Plotkin, Low-Speed
// Aerodynamics, 2nd ed., sec. 10.4.5 and 12.3): four straight segments c0->c1->c2->c3->c0. A ring
// of strength Gamma is equivalent to a constant-strength doublet panel of strength Gamma bounded by
// the ring (K&P sec. 10.4.3), which is how the lifting-surface panels are represented.
#include "common/host_device.hpp"
#include "common/vec3.hpp"
#include "common/vortex_segment.hpp"

namespace rw {

inline constexpr int kRingVelocityFlops = 4 * kSegmentVelocityFlops + 9;

// Corner order convention of the panel code: c0 = leading/root, c1 = leading/tip, c2 =
// trailing/tip, c3 = trailing/root, so that a positive Gamma puts a bound vortex along +span on the
// leading segment and produces lift along n = chordwise x spanwise. core: absolute core radius (m)
// of the segments (an absolute length, not one relative to the segment: the wake's trailing legs
// may be thousands of chords long and must stay sharp near the wing).
template <class T>
RW_HD Vec3T<T> ring_velocity(const Vec3T<T>& p, const Vec3T<T>& c0, const Vec3T<T>& c1,
                             const Vec3T<T>& c2, const Vec3T<T>& c3, T core) {
  Vec3T<T> u = segment_velocity_core(p, c0, c1, core);
  u += segment_velocity_core(p, c1, c2, core);
  u += segment_velocity_core(p, c2, c3, core);
  u += segment_velocity_core(p, c3, c0, core);
  return u;
}

}  // namespace rw
