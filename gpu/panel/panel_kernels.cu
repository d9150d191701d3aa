// CUDA kernels of the panel method. Double precision throughout: the influence matrix feeds an
// LU factorisation and the near-surface field must match the OpenMP reference to ~1e-12.
#include <cuda_runtime.h>

#include "common/panel_ring.hpp"
#include "common/panel_segment_field.hpp"
#include "gpu/cuda_check.cuh"
#include "gpu/panel/panel_kernels.cuh"

namespace rw::panel::cuda {
namespace {

// The nine gradient pointers travel by value (they are device pointers held in a host struct).
struct GradPointers {
  float* g[9];
};

// One thread per matrix entry, rings fastest so that the writes of a warp are contiguous.
__global__ void influence_kernel(const double* __restrict__ pts, const double* __restrict__ nrm,
                                 int n, const double* __restrict__ rings, int m, double core,
                                 double* __restrict__ a) {
  const int r = blockIdx.x * blockDim.x + threadIdx.x;
  const int i = blockIdx.y;
  if (r >= m || i >= n) return;
  const Vec3 p{pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]};
  const Vec3 nn{nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]};
  const double* c = rings + 12 * r;
  const Vec3 u = ring_velocity(p, Vec3{c[0], c[1], c[2]}, Vec3{c[3], c[4], c[5]},
                               Vec3{c[6], c[7], c[8]}, Vec3{c[9], c[10], c[11]}, core);
  a[static_cast<long long>(i) * m + r] = dot(u, nn);
}

// Segments are staged through shared memory in tiles of blockDim.x (n-body pattern, GPU Gems 3
// ch. 31); each thread evaluates the shared per-target loop on the tile.
__global__ void segment_field_kernel(const double* __restrict__ seg, int ns, const float* x,
                                     const float* y, const float* z, const float* sigma, int n,
                                     float* u, float* v, float* w, GradPointers grad,
                                     int want_grad) {
  extern __shared__ double tile[];
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  const int bs = blockDim.x;
  const Vec3 p = i < n ? Vec3{x[i], y[i], z[i]} : Vec3{};
  const double core = (i < n && sigma) ? sigma[i] : 0.0;
  Vec3 acc{};
  double g[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int start = 0; start < ns; start += bs) {
    const int cnt = min(bs, ns - start);
    __syncthreads();
    if (threadIdx.x < cnt)
      for (int q = 0; q < 8; ++q) tile[q * bs + threadIdx.x] = seg[q * ns + start + threadIdx.x];
    __syncthreads();
    if (i < n) {
      const SegmentArrays s{tile,          tile + bs,     tile + 2 * bs,
                            tile + 3 * bs, tile + 4 * bs, tile + 5 * bs,
                            tile + 6 * bs, tile + 7 * bs, cnt};
      if (want_grad) {
        double gt[9];
        acc += segments_velocity_gradient_at(s, p, core, gt);
        for (int k = 0; k < 9; ++k) g[k] += gt[k];
      } else {
        acc += segments_velocity_at(s, p, core);
      }
    }
  }
  if (i >= n) return;
  u[i] += static_cast<float>(acc.x);
  v[i] += static_cast<float>(acc.y);
  w[i] += static_cast<float>(acc.z);
  if (want_grad)
    for (int k = 0; k < 9; ++k)
      if (grad.g[k]) grad.g[k][i] += static_cast<float>(g[k]);
}

__global__ void segment_velocity_kernel(const double* __restrict__ seg, int ns,
                                        const double* __restrict__ pts, int n, double* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const SegmentArrays s{seg,          seg + ns,     seg + 2 * ns,
                        seg + 3 * ns, seg + 4 * ns, seg + 5 * ns,
                        seg + 6 * ns, seg + 7 * ns, ns};
  const Vec3 u = segments_velocity_at(s, Vec3{pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]}, 0.0);
  out[3 * i] = u.x;
  out[3 * i + 1] = u.y;
  out[3 * i + 2] = u.z;
}

}  // namespace

void gpu_panel_influence(const double* points, const double* normals, int n_points,
                         const double* rings, int n_rings, double core, double* a, void* stream,
                         int block_size) {
  if (n_points == 0 || n_rings == 0) return;
  const dim3 grid((n_rings + block_size - 1) / block_size, n_points);
  influence_kernel<<<grid, block_size, 0, static_cast<cudaStream_t>(stream)>>>(
      points, normals, n_points, rings, n_rings, core, a);
  RW_CUDA_CHECK_LAUNCH();
}

void gpu_segment_field(const double* segments, int n_seg, const float* x, const float* y,
                       const float* z, const float* sigma, int n, float* u, float* v, float* w,
                       float* const* grad, void* stream, int block_size) {
  if (n == 0 || n_seg == 0) return;
  const int blocks = (n + block_size - 1) / block_size;
  const std::size_t shmem = sizeof(double) * 8 * block_size;
  GradPointers gp{};
  const bool want = grad != nullptr && grad[0] != nullptr;
  for (int k = 0; k < 9; ++k) gp.g[k] = want ? grad[k] : nullptr;
  segment_field_kernel<<<blocks, block_size, shmem, static_cast<cudaStream_t>(stream)>>>(
      segments, n_seg, x, y, z, sigma, n, u, v, w, gp, want ? 1 : 0);
  RW_CUDA_CHECK_LAUNCH();
}

void gpu_segment_velocity(const double* segments, int n_seg, const double* points, int n,
                          double* velocity, void* stream, int block_size) {
  if (n == 0) return;
  const int blocks = (n + block_size - 1) / block_size;
  segment_velocity_kernel<<<blocks, block_size, 0, static_cast<cudaStream_t>(stream)>>>(
      segments, n_seg, points, n, velocity);
  RW_CUDA_CHECK_LAUNCH();
}

}  // namespace rw::panel::cuda
