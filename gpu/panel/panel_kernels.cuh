#pragma once
// Plain-pointer drivers of the panel method's CUDA kernels (no Eigen, no host headers beyond the
// standard library). Streams travel as void* (a cudaStream_t). Per-pair arithmetic: common/
// panel_ring.hpp and common/panel_segment_field.hpp, shared with the OpenMP backend.

namespace rw::panel::cuda {

// a[i * n_rings + r] = n_i . ring_velocity(x_i, ring r, core); points and normals as xyz
// triples (device), rings as 12 doubles each (device), a on the device.
void gpu_panel_influence(const double* points, const double* normals, int n_points,
                         const double* rings, int n_rings, double core, double* a, void* stream,
                         int block_size);

// Adds the velocity (and, when grad[0] is not null, the gradient) induced by n_seg segments
// (packed: ax ay az bx by bz gamma core, n_seg each, device) at n particles (device float arrays;
// sigma is the target core). grad holds 9 device pointers or nulls.
void gpu_segment_field(const double* segments, int n_seg, const float* x, const float* y,
                       const float* z, const float* sigma, int n, float* u, float* v, float* w,
                       float* const* grad, void* stream, int block_size);

// Same at double-precision host-side points copied to the device (xyz triples), writing velocity
// triples (overwrites).
void gpu_segment_velocity(const double* segments, int n_seg, const double* points, int n,
                          double* velocity, void* stream, int block_size);

}  // namespace rw::panel::cuda
