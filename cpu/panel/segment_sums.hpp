#pragma once
// The OpenMP backend's per-target segment sums (cpu/panel/panel_kernels_cpu.cpp), in double: what
// PanelKernels::segment_velocity and add_field_at_particles evaluate at each point before their
// outputs (double and float) are written. Declared for the tests, which check them against the
// plain per-pair loop to round-off.
#include "common/panel_segment_field.hpp"
#include "common/vec3.hpp"

namespace rw::panel::cpu {

// Velocity of all segments at x (out[0..2]) and, with `gradient`, du_i/dx_j in out[3 + 3 i + j];
// pair cores max(segment core, target_core).
void segment_sums(const SegmentArrays& s, const Vec3& x, double target_core, bool gradient,
                  double* out);

}  // namespace rw::panel::cpu
