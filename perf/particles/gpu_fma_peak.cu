// CUDA FP32 FMA peak by measurement: every thread runs 8 independent FFMA chains (hiding the
// 4-cycle latency at full issue rate), enough blocks to fill every SM several times; FLOP/s with
// one FMA counted as 2 flops, timed with events after a warm-up launch.
#include <cuda_runtime.h>

#include "gpu/cuda_check.cuh"
#include "perf/particles/peaks.hpp"

namespace rw::particles::perf {
namespace {

constexpr int kChains = 8;
constexpr int kIterations = 1024;

__global__ void fma_kernel(float* out, float a, float b) {
  float acc[kChains];
#pragma unroll
  for (int c = 0; c < kChains; ++c) acc[c] = float(threadIdx.x + c);
  for (int i = 0; i < kIterations; ++i) {
#pragma unroll
    for (int c = 0; c < kChains; ++c) acc[c] = fmaf(acc[c], a, b);
  }
  float s = 0.0f;
#pragma unroll
  for (int c = 0; c < kChains; ++c) s += acc[c];
  if (s == 1.2345f) out[0] = s;  // practically never: keeps the chains alive
}

}  // namespace

double gpu_fp32_peak_flops() {
  static const double peak = [] {
    int dev = 0, sms = 0;
    RW_CUDA_CHECK(cudaGetDevice(&dev));
    RW_CUDA_CHECK(cudaDeviceGetAttribute(&sms, cudaDevAttrMultiProcessorCount, dev));
    float* d = nullptr;
    RW_CUDA_CHECK(cudaMalloc(&d, sizeof(float)));
    const int threads = 256, blocks = sms * 8 * 4;
    cudaEvent_t e0, e1;
    RW_CUDA_CHECK(cudaEventCreate(&e0));
    RW_CUDA_CHECK(cudaEventCreate(&e1));
    fma_kernel<<<blocks, threads>>>(d, 0.9999f, 1e-6f);
    RW_CUDA_CHECK_LAUNCH();
    float best_ms = 1e30f;
    for (int r = 0; r < 5; ++r) {
      RW_CUDA_CHECK(cudaEventRecord(e0));
      fma_kernel<<<blocks, threads>>>(d, 0.9999f, 1e-6f);
      RW_CUDA_CHECK_LAUNCH();
      RW_CUDA_CHECK(cudaEventRecord(e1));
      RW_CUDA_CHECK(cudaEventSynchronize(e1));
      float ms = 0.0f;
      RW_CUDA_CHECK(cudaEventElapsedTime(&ms, e0, e1));
      best_ms = ms < best_ms ? ms : best_ms;
    }
    cudaEventDestroy(e0);
    cudaEventDestroy(e1);
    cudaFree(d);
    return double(blocks) * threads * kIterations * kChains * 2.0 / (best_ms * 1e-3);
  }();
  return peak;
}

}  // namespace rw::particles::perf
