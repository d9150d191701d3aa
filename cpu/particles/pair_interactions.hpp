#pragma once
// All-pairs particle interactions on raw structure-of-arrays pointers (FP32), shared by the CPU
// engine and the benchmarks. Per-pair math is common/vortex_kernels.hpp.
#include <cstddef>

#include "common/particle_types.hpp"

// On a function holding an `omp simd` loop: one clone per instruction set, the loader's resolver
// picks one (GCC function multiversioning). The attribute sits on the function holding the loop
// itself: a loop inlined into a clone from a function without it is not vectorised for the
// clone's instruction set.
#define RW_PARTICLE_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))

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
// The same for targets [begin, end) on the calling thread (for callers that thread themselves).
void pair_interactions_serial(Kernel kernel, PairMode mode, const SourceArrays& sources,
                              const TargetArrays& targets, const PairOutputs& out,
                              std::size_t begin, std::size_t end);

}  // namespace rw::particles::cpu
