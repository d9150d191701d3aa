// Every variant of the CUDA all-pairs driver (kernel x mode x targets per thread x block size)
// against the FP64 reference on a fresh random cloud whose size is no multiple of any tile, so the
// padded tail of the last tile and the idle targets of the last block are exercised. Skips without
// a device.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/backend.hpp"
#include "cpu/particles/reference_biot_savart.hpp"
#include "gpu/particles/device_buffer.cuh"
#include "gpu/particles/pair_kernels.cuh"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::test {
namespace {

using gpu::DeviceArray;

void upload(DeviceArray<float>& d, const std::vector<float>& h) {
  d.reserve(h.size(), 0, nullptr);
  RW_CUDA_CHECK(cudaMemcpy(d.get(), h.data(), h.size() * sizeof(float), cudaMemcpyHostToDevice));
}

std::vector<float> download(const DeviceArray<float>& d, std::size_t n) {
  std::vector<float> h(n);
  RW_CUDA_CHECK(cudaMemcpy(h.data(), d.get(), n * sizeof(float), cudaMemcpyDeviceToHost));
  return h;
}

// Relative L2 bound 1e-5: FP32 sums of ~3000 terms with rsqrtf (2 ulp) against FP64, as in
// test_engine_parity.cpp; a wrong index, a missed tile or a race shows as O(1e-2) or larger.
TEST(CudaPairKernels, AllVariantsMatchFp64Reference) {
  if (cuda_device_info().device_count == 0) GTEST_SKIP() << cuda_device_info().error;
  std::random_device seed;
  const unsigned seed_value = seed();
  std::mt19937 rng(seed_value);
  const std::size_t n = 2999;
  const ParticleArrays cloud = random_cloud(rng, n, 0.05, 0.3);
  const auto ps = reference::from_arrays(cloud);
  std::array<DeviceArray<float>, 7> src;
  upload(src[0], cloud.x);
  upload(src[1], cloud.y);
  upload(src[2], cloud.z);
  upload(src[3], cloud.alpha_x);
  upload(src[4], cloud.alpha_y);
  upload(src[5], cloud.alpha_z);
  upload(src[6], cloud.sigma);
  std::array<DeviceArray<float>, 15> out;
  for (auto& o : out) o.reserve(n, 0, nullptr);
  const gpu::SourcePointers sp{src[0].get(), src[1].get(), src[2].get(), src[3].get(),
                               src[4].get(), src[5].get(), src[6].get(), n};
  const gpu::TargetPointers tp{
      src[0].get(), src[1].get(), src[2].get(), src[3].get(), src[4].get(), src[5].get(), n};
  for (Kernel k : {Kernel::winckelmans_leonard, Kernel::gaussian}) {
    std::vector<reference::VelocityGradient> ref(n);
    for (std::size_t i = 0; i < n; ++i) ref[i] = reference::induced(k, ps, ps[i].x);
    for (gpu::PairMode m : {gpu::PairMode::velocity, gpu::PairMode::transposed,
                            gpu::PairMode::classical, gpu::PairMode::gradient}) {
      for (int tpt : {1, 2, 4}) {
        for (int block : {64, 128, 256}) {
          for (auto& o : out) RW_CUDA_CHECK(cudaMemset(o.get(), 0, n * sizeof(float)));
          gpu::OutputPointers op{out[0].get(),
                                 out[1].get(),
                                 out[2].get(),
                                 out[3].get(),
                                 out[4].get(),
                                 out[5].get(),
                                 {}};
          for (int c = 0; c < 9; ++c) op.grad[c] = out[6 + c].get();
          gpu::pair_interactions(k, m, sp, tp, op, block, tpt, nullptr);
          RW_CUDA_CHECK(cudaDeviceSynchronize());
          std::vector<float> h[15];
          for (int c = 0; c < 15; ++c) h[c] = download(out[c], n);
          double eu = 0, nu = 0, ed = 0, nd = 0;
          for (std::size_t i = 0; i < n; ++i) {
            for (int c = 0; c < 3; ++c) {
              eu += std::pow(h[c][i] - ref[i].u[c], 2);
              nu += std::pow(ref[i].u[c], 2);
            }
            if (m == gpu::PairMode::transposed || m == gpu::PairMode::classical) {
              const Vec3 d = reference::stretching(
                  m == gpu::PairMode::transposed ? Stretching::transposed : Stretching::classical,
                  ps[i].alpha, ref[i]);
              for (int c = 0; c < 3; ++c) {
                ed += std::pow(h[3 + c][i] - d[c], 2);
                nd += std::pow(d[c], 2);
              }
            } else if (m == gpu::PairMode::gradient) {
              for (int c = 0; c < 9; ++c) {
                ed += std::pow(h[6 + c][i] - ref[i].g[c / 3][c % 3], 2);
                nd += std::pow(ref[i].g[c / 3][c % 3], 2);
              }
            }
          }
          const std::string what = "seed " + std::to_string(seed_value) + " kernel " +
                                   std::to_string(int(k)) + " mode " + std::to_string(int(m)) +
                                   " tpt " + std::to_string(tpt) + " block " +
                                   std::to_string(block);
          EXPECT_LT(std::sqrt(eu / nu), 1e-5) << what;
          if (nd > 0) {
            EXPECT_LT(std::sqrt(ed / nd), 1e-5) << what;
          }
          if (m == gpu::PairMode::velocity && tpt == 2 && block == 128)
            std::printf("[measured] cuda kernel %d velocity rel L2 %.2e\n", int(k),
                        std::sqrt(eu / nu));
          if (m == gpu::PairMode::transposed && tpt == 2 && block == 128)
            std::printf("[measured] cuda kernel %d transposed stretching rel L2 %.2e\n", int(k),
                        std::sqrt(ed / nd));
        }
      }
    }
  }
}

}  // namespace
}  // namespace rw::particles::test
