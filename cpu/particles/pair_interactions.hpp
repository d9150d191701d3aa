#pragma once
// All-pairs particle interactions on raw structure-of-arrays pointers (FP32), shared by the CPU
// engine and the benchmarks. Per-pair math is common/vortex_kernels.hpp.
#include <cstddef>

#include "common/particle_types.hpp"

namespace rw::particles::cpu {

// What one pass computes per target.
enum class PairMode {
  velocity,    // u
  transposed,  // u and transposed stretching of the target strength
  classical,   // u and classical stretching
  gradient,    // u and du_i/dx_j
};

struct SourceArrays {
  const float *x, *y, *z, *alpha_x, *alpha_y, *alpha_z, *sigma;
  std::size_t count;
};

// Target points; alpha_* only for the stretching modes.
struct TargetArrays {
  const float *x, *y, *z;
  const float *alpha_x = nullptr, *alpha_y = nullptr, *alpha_z = nullptr;
  std::size_t count;
};

// Results are ADDED: u, v, w always; dalpha_* in the stretching modes; grad[9] (du_i/dx_j at
// 3 i + j) in gradient mode.
struct PairOutputs {
  float *u, *v, *w;
  float *dalpha_x = nullptr, *dalpha_y = nullptr, *dalpha_z = nullptr;
  float* grad[9] = {};
};

// OpenMP over targets; the loop over sources vectorises (see the .cpp for how).
void pair_interactions(Kernel kernel, PairMode mode, const SourceArrays& sources,
                       const TargetArrays& targets, const PairOutputs& out);

}  // namespace rw::particles::cpu
