// CUDA backend against the OpenMP reference, written once and run where a device exists: the
// influence matrix and the segment field in double precision (relative L2 1e-12: same per-pair
// code, only the summation order differs), and CT of a short hover run (the particle engines
// store FP32 arrays and the CUDA one uses rsqrtf: 1e-3 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/backend.hpp"
#include "common/error.hpp"
#include "cpu/panel/panel_kernels.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "tests/panel/caradonna_tung_case.hpp"

namespace rw::panel {
namespace {

bool have_device() { return cuda_device_info().device_count > 0; }

double rel_l2(const std::vector<double>& a, const std::vector<double>& b) {
  double num = 0.0, den = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    num += (a[k] - b[k]) * (a[k] - b[k]);
    den += b[k] * b[k];
  }
  return std::sqrt(num / den);
}

TEST(BackendParity, InfluenceMatrixAndSegmentVelocity) {
  if (!have_device()) GTEST_SKIP() << "no CUDA device: " << cuda_device_info().error;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec3> pts(300), nrm(300);
  for (int i = 0; i < 300; ++i) {
    pts[i] = Vec3{d(rng), d(rng), d(rng)};
    nrm[i] = Vec3{d(rng), d(rng), d(rng)} / std::sqrt(3.0);
  }
  std::vector<double> rings(12 * 200);
  for (double& v : rings) v = d(rng);
  auto cpu = make_cpu_panel_kernels();
  auto gpu = make_cuda_panel_kernels();
  std::vector<double> a_cpu, a_gpu;
  cpu->influence_matrix(pts, nrm, rings, 1e-6, a_cpu);
  gpu->influence_matrix(pts, nrm, rings, 1e-6, a_gpu);
  EXPECT_LT(rel_l2(a_gpu, a_cpu), 1e-12);
  SegmentSet seg;
  for (int k = 0; k < 150; ++k)
    seg.add(Vec3{d(rng), d(rng), d(rng)}, Vec3{d(rng), d(rng), d(rng)}, d(rng),
            0.05 * (1 + d(rng)));
  std::vector<Vec3> u_cpu(pts.size()), u_gpu(pts.size());
  cpu->segment_velocity(seg, pts, u_cpu);
  gpu->segment_velocity(seg, pts, u_gpu);
  std::vector<double> fc, fg;
  for (std::size_t k = 0; k < pts.size(); ++k)
    for (int i = 0; i < 3; ++i) {
      fc.push_back(u_cpu[k][i]);
      fg.push_back(u_gpu[k][i]);
    }
  EXPECT_LT(rel_l2(fg, fc), 1e-12);
}

TEST(BackendParity, HoverThrustCoefficient) {
  if (!have_device()) GTEST_SKIP() << "no CUDA device: " << cuda_device_info().error;
  const Case c = testing::caradonna_tung(8.0, 4, 12, 10.0, 1.0);
  double ct[2];
  int k = 0;
  for (Backend b : {Backend::cpu, Backend::cuda}) {
    RotorSolver s(c, b);
    for (int step = 0; step < 36; ++step) s.advance();
    ct[k++] = s.rotor_loads().ct;
  }
  EXPECT_NEAR(ct[1] / ct[0], 1.0, 1e-3);
}

// The wake step of the CUDA backend runs on a worker thread between start_advance() and
// finish_advance() while the host reads the step's loads (what the coupled solver does with the
// beams) and makes the next step's matrix: the result must not depend on it. Same kernels in the
// same order on the device, so the CT history agrees to round-off of the final sum (1e-12
// relative; it is bitwise here in practice).
TEST(BackendParity, SplitStepWithHostWorkMatchesAdvance) {
  if (!have_device()) GTEST_SKIP() << "no CUDA device: " << cuda_device_info().error;
  const Case c = testing::caradonna_tung(8.0, 4, 12, 10.0, 1.0);
  RotorSolver plain(c, Backend::cuda), split(c, Backend::cuda);
  for (int step = 0; step < 36; ++step) {
    plain.advance();
    split.start_advance();
    double lift = 0.0;  // host work inside the window, on this step's loads
    for (const SectionLoad& q : split.section_loads(0)) lift += q.dL_dr * q.width;
    EXPECT_TRUE(std::isfinite(lift));
    EXPECT_EQ(split.wake_step_in_flight(), step > 0) << "step " << step;
    split.prepare_next_step();  // the next matrix on the GPU while the wake step runs there
    split.finish_advance();
    ASSERT_NEAR(split.rotor_loads().ct, plain.rotor_loads().ct,
                1e-12 * std::abs(plain.rotor_loads().ct))
        << "step " << step;
  }
  EXPECT_EQ(split.wake()->count(), plain.wake()->count());
}

// The two halves of a step pair up: anything else is a programming error, reported as such.
TEST(RotorSolverSteps, HalvesOfAStepMustPairUp) {
  const Case c = testing::caradonna_tung(8.0, 4, 12, 10.0, 1.0);
  RotorSolver s(c, Backend::cpu);
  EXPECT_THROW(s.finish_advance(), Error);
  s.start_advance();
  EXPECT_THROW(s.start_advance(), Error);
  s.finish_advance();
  EXPECT_EQ(s.steps(), 1);
  EXPECT_DOUBLE_EQ(s.time(), s.dt());
}

}  // namespace
}  // namespace rw::panel
