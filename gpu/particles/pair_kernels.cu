// Tiled all-pairs kernels (cuda-samples n-body, GPU Gems 3 ch. 31): each block stages a tile of
// blockDim.x sources in shared memory (two float4 per source: x, y, z, sigma^2 or sigma; alpha),
// every thread reads the whole tile as broadcasts and accumulates for TPT targets held in
// registers (register blocking: one shared-memory load serves TPT pairs). Per-pair math is
// common/vortex_kernels.hpp; flops per pair are declared there.
// Few targets (the collocation points, the strip-end markers: a few blocks for 1e5 sources) would
// leave most of the card idle, each thread summing every source in turn: the sources are then
// split into gridDim.y chunks, whose partial sums meet in atomic adds (all finishes are linear).
#include <algorithm>

#include "common/vortex_kernels.hpp"
#include "gpu/cuda_check.cuh"
#include "gpu/particles/pair_kernels.cuh"

namespace rw::particles::gpu {
namespace {

template <Kernel K, PairMode M, int TPT>
__global__ void pair_kernel(SourcePointers s, TargetPointers t, OutputPointers o) {
  extern __shared__ float4 smem[];
  float4* sh_pos = smem;
  float4* sh_alpha = smem + blockDim.x;
  const int B = blockDim.x;
  const std::size_t first = std::size_t(blockIdx.x) * B * TPT + threadIdx.x;
  const std::size_t chunk = (s.count + gridDim.y - 1) / gridDim.y;
  const std::size_t begin = std::size_t(blockIdx.y) * chunk;
  const std::size_t end = begin + chunk < s.count ? begin + chunk : s.count;
  const bool split = gridDim.y > 1;
  auto add = [split](float* p, float v) {
    if (split)
      atomicAdd(p, v);
    else
      *p += v;
  };

  Vec3f xt[TPT], at[TPT];
  PairSums<float> acc[TPT];
  float Mg[TPT][M == PairMode::gradient ? 9 : 1] = {};
#pragma unroll
  for (int q = 0; q < TPT; ++q) {
    const std::size_t i = first + std::size_t(q) * B;
    const bool in = i < t.count;
    xt[q] = in ? Vec3f{t.x[i], t.y[i], t.z[i]} : Vec3f{};
    if constexpr (M == PairMode::transposed || M == PairMode::classical)
      at[q] = in ? Vec3f{t.alpha_x[i], t.alpha_y[i], t.alpha_z[i]} : Vec3f{};
    acc[q] = {};
  }

  for (std::size_t tile = begin; tile < end; tile += B) {
    const std::size_t j = tile + threadIdx.x;
    if (j < end) {
      const float sg = s.sigma[j];
      sh_pos[threadIdx.x] =
          make_float4(s.x[j], s.y[j], s.z[j], K == Kernel::gaussian ? sg : sg * sg);
      sh_alpha[threadIdx.x] = make_float4(s.alpha_x[j], s.alpha_y[j], s.alpha_z[j], 0.0f);
    } else {
      // Padding: zero strength contributes nothing; a unit core keeps the factors finite.
      sh_pos[threadIdx.x] = make_float4(0.0f, 0.0f, 0.0f, 1.0f);
      sh_alpha[threadIdx.x] = make_float4(0.0f, 0.0f, 0.0f, 0.0f);
    }
    __syncthreads();
#pragma unroll 8
    for (int k = 0; k < B; ++k) {
      const float4 p = sh_pos[k];
      const float4 a4 = sh_alpha[k];
      const Vec3f as{a4.x, a4.y, a4.z};
#pragma unroll
      for (int q = 0; q < TPT; ++q) {
        const Vec3f r{xt[q].x - p.x, xt[q].y - p.y, xt[q].z - p.z};
        const float r2 = dot(r, r);
        float f, fp;
        if constexpr (K == Kernel::winckelmans_leonard) {
          if constexpr (M == PairMode::velocity) {
            f = wl_f(r2, p.w);
            fp = 0.0f;
          } else {
            wl_factors(r2, p.w, f, fp);
          }
        } else {
          gaussian_factors(r2, p.w, f, fp);
        }
        if constexpr (M == PairMode::velocity) {
          add_velocity(r, as, f, acc[q].U);
        } else if constexpr (M == PairMode::transposed) {
          add_transposed(r, as, at[q], f, fp, acc[q]);
        } else if constexpr (M == PairMode::classical) {
          add_classical(r, as, at[q], f, fp, acc[q]);
        } else {
          add_gradient(r, as, f, fp, acc[q].U, acc[q].A, Mg[q]);
        }
      }
    }
    __syncthreads();
  }

#pragma unroll
  for (int q = 0; q < TPT; ++q) {
    const std::size_t i = first + std::size_t(q) * B;
    if (i >= t.count) continue;
    const Vec3f u = finish_velocity(acc[q].U);
    add(&o.u[i], u.x);
    add(&o.v[i], u.y);
    add(&o.w[i], u.z);
    if constexpr (M == PairMode::transposed || M == PairMode::classical) {
      const Vec3f da = M == PairMode::transposed ? finish_transposed(acc[q], at[q])
                                                 : finish_classical(acc[q], at[q]);
      add(&o.dalpha_x[i], da.x);
      add(&o.dalpha_y[i], da.y);
      add(&o.dalpha_z[i], da.z);
    } else if constexpr (M == PairMode::gradient) {
      float g[9];
      finish_gradient(Mg[q], acc[q].A, g);
#pragma unroll
      for (int c = 0; c < 9; ++c) add(&o.grad[c][i], g[c]);
    }
  }
}

// Chunks of sources per target block: enough blocks for four per SM, each chunk at least
// kMinTilesPerChunk tiles long (shorter ones would spend more on atomics than on pairs).
unsigned source_chunks(unsigned target_blocks, std::size_t sources, int block) {
  constexpr std::size_t kMinTilesPerChunk = 16;
  static const int sms = [] {
    int device = 0, count = 0;
    RW_CUDA_CHECK(cudaGetDevice(&device));
    RW_CUDA_CHECK(cudaDeviceGetAttribute(&count, cudaDevAttrMultiProcessorCount, device));
    return count;
  }();
  const std::size_t wanted = 4 * std::size_t(sms);
  if (target_blocks >= wanted) return 1;
  const std::size_t by_blocks = (wanted + target_blocks - 1) / target_blocks;
  const std::size_t by_length = sources / (kMinTilesPerChunk * std::size_t(block));
  return unsigned(std::max<std::size_t>(1, std::min<std::size_t>({by_blocks, by_length, 65535})));
}

template <Kernel K, PairMode M, int TPT>
void launch(const SourcePointers& s, const TargetPointers& t, const OutputPointers& o, int block,
            cudaStream_t stream) {
  const std::size_t per_block = std::size_t(block) * TPT;
  const unsigned grid = unsigned((t.count + per_block - 1) / per_block);
  const std::size_t shared = 2 * sizeof(float4) * std::size_t(block);
  const unsigned chunks = source_chunks(grid, s.count, block);
  pair_kernel<K, M, TPT><<<dim3(grid, chunks), block, shared, stream>>>(s, t, o);
  RW_CUDA_CHECK_LAUNCH();
}

template <Kernel K, PairMode M>
void launch_tpt(int tpt, const SourcePointers& s, const TargetPointers& t, const OutputPointers& o,
                int block, cudaStream_t stream) {
  switch (tpt) {
    case 1:
      launch<K, M, 1>(s, t, o, block, stream);
      break;
    case 2:
      launch<K, M, 2>(s, t, o, block, stream);
      break;
    case 4:
      launch<K, M, 4>(s, t, o, block, stream);
      break;
    default:
      throw rw::Error("pair_interactions: targets_per_thread must be 1, 2 or 4, got " +
                      std::to_string(tpt));
  }
}

template <Kernel K>
void launch_mode(PairMode m, int tpt, const SourcePointers& s, const TargetPointers& t,
                 const OutputPointers& o, int block, cudaStream_t stream) {
  switch (m) {
    case PairMode::velocity:
      launch_tpt<K, PairMode::velocity>(tpt, s, t, o, block, stream);
      break;
    case PairMode::transposed:
      launch_tpt<K, PairMode::transposed>(tpt, s, t, o, block, stream);
      break;
    case PairMode::classical:
      launch_tpt<K, PairMode::classical>(tpt, s, t, o, block, stream);
      break;
    case PairMode::gradient:
      launch_tpt<K, PairMode::gradient>(tpt, s, t, o, block, stream);
      break;
  }
}

}  // namespace

// Two targets a thread for every mode, the gradient's nine sums a target included: on an H100,
// 28.6 ms instead of 30.9 at 131 072 particles and 114.3 instead of 119.4 at 262 144
// (BM_CudaPairsGradient, perf/README.md).
int default_targets_per_thread(PairMode) { return 2; }

void pair_interactions(Kernel kernel, PairMode mode, const SourcePointers& sources,
                       const TargetPointers& targets, const OutputPointers& out, int block_size,
                       int targets_per_thread, cudaStream_t stream) {
  if (targets.count == 0 || sources.count == 0) return;
  if (block_size < 32 || block_size > 1024 || block_size % 32 != 0)
    throw rw::Error("pair_interactions: block size " + std::to_string(block_size) +
                    " is not a multiple of 32 in [32, 1024]");
  if (kernel == Kernel::winckelmans_leonard)
    launch_mode<Kernel::winckelmans_leonard>(mode, targets_per_thread, sources, targets, out,
                                             block_size, stream);
  else
    launch_mode<Kernel::gaussian>(mode, targets_per_thread, sources, targets, out, block_size,
                                  stream);
}

}  // namespace rw::particles::gpu
