#pragma once
// Driver of the tiled all-pairs kernels: raw device pointers, sizes, stream, block size. Host code
// calls it without seeing any device code (HOOMD-blue's gpu_compute_* pattern).
#include <cuda_runtime.h>

#include <cstddef>

#include "common/particle_types.hpp"

namespace rw::particles::gpu {

enum class PairMode { velocity, transposed, classical, gradient };

struct SourcePointers {
  const float *x, *y, *z, *alpha_x, *alpha_y, *alpha_z, *sigma;
  std::size_t count;
};

// alpha_* only for the stretching modes.
struct TargetPointers {
  const float *x, *y, *z;
  const float *alpha_x, *alpha_y, *alpha_z;
  std::size_t count;
};

// Results are ADDED (u, v, w; dalpha_* for stretching; grad[9] for gradient mode).
struct OutputPointers {
  float *u, *v, *w;
  float *dalpha_x, *dalpha_y, *dalpha_z;
  float* grad[9];
};

// targets_per_thread: 1, 2 or 4 (register blocking).
void pair_interactions(Kernel kernel, PairMode mode, const SourcePointers& sources,
                       const TargetPointers& targets, const OutputPointers& out, int block_size,
                       int targets_per_thread, cudaStream_t stream);

// Default register blocking for a mode, chosen from the benchmarks (perf/README.md).
int default_targets_per_thread(PairMode mode);

}  // namespace rw::particles::gpu
