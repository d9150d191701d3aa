// CUDA pair throughput versus N (W&L kernel): velocity + transposed stretching and velocity only,
// with register blocking (targets per thread) and block size as arguments. Timed with CUDA events
// around one launch after a warm-up (manual time; Google Benchmark repeats and reports), inputs
// fresh random clouds. Counters: interactions/s, GFLOP/s at the declared flops per pair, fraction
// of the FP32 FMA peak measured in this process.
#include <benchmark/benchmark.h>
#include <cuda_runtime.h>

#include <array>
#include <random>

#include "common/backend.hpp"
#include "common/vortex_kernels.hpp"
#include "gpu/particles/device_buffer.cuh"
#include "gpu/particles/pair_kernels.cuh"
#include "perf/particles/peaks.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::perf {
namespace {

using gpu::DeviceArray;

void cuda_pairs(benchmark::State& state, gpu::PairMode mode, int flops) {
  if (cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  const std::size_t n = std::size_t(state.range(0));
  const int tpt = int(state.range(1));
  const int block = int(state.range(2));
  std::mt19937 rng(2);
  const ParticleArrays a = test::random_cloud(rng, n, 0.05, 0.2);
  std::array<DeviceArray<float>, 7> src;
  // Gradient mode writes du_i/dx_j into nine more arrays.
  std::array<DeviceArray<float>, 15> out;
  const std::vector<float>* h[7] = {&a.x, &a.y, &a.z, &a.alpha_x, &a.alpha_y, &a.alpha_z, &a.sigma};
  for (int k = 0; k < 7; ++k) {
    src[k].reserve(n, 0, nullptr);
    RW_CUDA_CHECK(
        cudaMemcpy(src[k].get(), h[k]->data(), n * sizeof(float), cudaMemcpyHostToDevice));
  }
  for (auto& o : out) {
    o.reserve(n, 0, nullptr);
    RW_CUDA_CHECK(cudaMemset(o.get(), 0, n * sizeof(float)));
  }
  const gpu::SourcePointers sp{src[0].get(), src[1].get(), src[2].get(), src[3].get(),
                               src[4].get(), src[5].get(), src[6].get(), n};
  const gpu::TargetPointers tp{
      src[0].get(), src[1].get(), src[2].get(), src[3].get(), src[4].get(), src[5].get(), n};
  gpu::OutputPointers op{
      out[0].get(), out[1].get(), out[2].get(), out[3].get(), out[4].get(), out[5].get(), {}};
  for (int k = 0; k < 9; ++k) op.grad[k] = out[6 + k].get();
  gpu::Stream stream;
  gpu::Event e0(cudaEventDefault), e1(cudaEventDefault);
  gpu::pair_interactions(Kernel::winckelmans_leonard, mode, sp, tp, op, block, tpt, stream.get());
  stream.synchronize();
  double seconds = 0.0;
  for (auto _ : state) {
    e0.record(stream.get());
    gpu::pair_interactions(Kernel::winckelmans_leonard, mode, sp, tp, op, block, tpt, stream.get());
    e1.record(stream.get());
    e1.synchronize();
    float ms = 0.0f;
    RW_CUDA_CHECK(cudaEventElapsedTime(&ms, e0.get(), e1.get()));
    state.SetIterationTime(ms * 1e-3);
    seconds += ms * 1e-3;
  }
  const double pairs_per_s = double(n) * double(n) * double(state.iterations()) / seconds;
  const double peak = gpu_fp32_peak_flops();
  state.counters["interactions_per_s"] = pairs_per_s;
  state.counters["gflops"] = pairs_per_s * flops * 1e-9;
  state.counters["peak_gflops"] = peak * 1e-9;
  state.counters["fraction_of_peak"] = pairs_per_s * flops / peak;
  state.SetLabel(cuda_device_info().name);
}

void BM_CudaPairsTransposed(benchmark::State& s) {
  cuda_pairs(s, gpu::PairMode::transposed, kFlopsVelocityStretching);
}
void BM_CudaPairsVelocity(benchmark::State& s) {
  cuda_pairs(s, gpu::PairMode::velocity, kFlopsVelocity);
}
void BM_CudaPairsGradient(benchmark::State& s) {
  cuda_pairs(s, gpu::PairMode::gradient, kFlopsVelocityGradient);
}

// Sweep N = 2^12 ... 2^20 at the engine's defaults (2 targets per thread, 128 threads), the plain
// tiled kernel (1 target per thread) beside it, and a tuning grid at N = 2^18.
void sizes(benchmark::internal::Benchmark* b, int tpt, int block) {
  for (int e = 12; e <= 20; ++e) b->Args({1 << e, tpt, block});
}
BENCHMARK(BM_CudaPairsTransposed)->Apply([](auto* b) { sizes(b, 2, 128); }) -> UseManualTime();
BENCHMARK(BM_CudaPairsTransposed)->Apply([](auto* b) { sizes(b, 1, 128); }) -> UseManualTime();
BENCHMARK(BM_CudaPairsVelocity)->Apply([](auto* b) { sizes(b, 2, 128); }) -> UseManualTime();
BENCHMARK(BM_CudaPairsGradient)
    ->Args({1 << 18, 1, 128})
    ->Args({1 << 18, 2, 128})
    ->Args({1 << 17, 1, 128})
    ->Args({1 << 17, 2, 128})
    ->UseManualTime();
BENCHMARK(BM_CudaPairsTransposed)
    ->ArgsProduct({{1 << 18}, {1, 2, 4}, {64, 128, 256, 512}})
    ->UseManualTime()
    ->Name("BM_CudaPairsTransposedTuning");

void BM_CudaFp32Peak(benchmark::State& state) {
  if (cuda_device_info().device_count == 0) {
    state.SkipWithError("no CUDA device");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(gpu_fp32_peak_flops());
  state.counters["peak_gflops"] = gpu_fp32_peak_flops() * 1e-9;
  state.SetLabel(cuda_device_info().name);
}
BENCHMARK(BM_CudaFp32Peak)->Iterations(1);

}  // namespace
}  // namespace rw::particles::perf
