// The rigid-run driver: files, headers with units, and headline values consistent with the
// per-step totals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cpu/panel/run_rigid.hpp"
#include "tests/panel/caradonna_tung_case.hpp"

namespace rw::panel {
namespace {

std::string first_line(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string l;
  std::getline(f, l);
  return l;
}

TEST(RunRigid, WritesLoadsRotorTipVortexAndParaviewFiles) {
  Case c = testing::caradonna_tung(8.0, 3, 6, 20.0, 1.0);
  c.outputs.vtk_every_steps = 9;
  const auto dir = std::filesystem::path(RW_BINARY_DIR) / "test_output" / "panel_run_rigid";
  std::filesystem::remove_all(dir);
  int calls = 0;
  const RigidRunSummary s = run_rigid(c, Backend::cpu, dir, [&](const RunProgress&) { ++calls; });
  EXPECT_EQ(s.steps, 18);
  EXPECT_EQ(calls, 18);
  EXPECT_EQ(s.factorisations, 1);  // hover: one factorisation for the whole run
  EXPECT_GT(s.ct, 0.0);
  EXPECT_TRUE(std::isfinite(s.figure_of_merit));
  EXPECT_EQ(first_line(dir / "loads.csv"),
            "time_s,azimuth_deg,blade,r_over_R,dL_dr_N_per_m,dD_dr_N_per_m,dM_dr_N_m_per_m,Cn,Cm,"
            "Cn_M2,alpha_eff_deg,Mach");
  EXPECT_NE(first_line(dir / "rotor.csv").find("thrust_N"), std::string::npos);
  EXPECT_EQ(first_line(dir / "tip_vortex.csv"), "wake_age_deg,r_over_R,z_over_R");
  EXPECT_TRUE(std::filesystem::exists(dir / "rotor.pvd"));
  EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / "blades_000009.vtp"));
  EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / "wake_000009.vtp"));
  // Thrust from CT: T = CT rho pi R^2 (Omega R)^2.
  const double R = c.rotor.radius, oR = c.operating.omega * R;
  EXPECT_NEAR(s.thrust_N, s.ct * c.operating.density * 3.14159265358979 * R * R * oR * oR,
              1e-9 * s.thrust_N);
}

// A diverging run stops at the failed step with its outputs so far: the stretching guard set to 1
// (no particle stronger than the strongest released) trips within the first steps; the summary
// says why and which particle, with the steps done and their timings, rotor.csv has a row for
// each of them and the stopped state is kept for ParaView.
TEST(RunRigid, DivergedRunStopsWithItsOutputsSoFar) {
  Case c = testing::caradonna_tung(8.0, 3, 6, 20.0, 1.0);
  c.wake.max_stretch = 1.0;
  const auto dir = std::filesystem::path(RW_BINARY_DIR) / "test_output" / "panel_run_diverged";
  std::filesystem::remove_all(dir);
  const RigidRunSummary s = run_rigid(c, Backend::cpu, dir);
  ASSERT_FALSE(s.divergence.empty());
  EXPECT_NE(s.divergence.find("strongest particle released"), std::string::npos);
  EXPECT_NE(s.divergence.find("trailing particle of blade"), std::string::npos) << s.divergence;
  EXPECT_TRUE(std::filesystem::exists(dir / "vtk" / "diverged_wake.vtp"));
  EXPECT_GT(s.steps, 0);
  EXPECT_LT(s.steps, 18);
  EXPECT_GT(s.timings.influence, 0.0);
  EXPECT_GT(s.timings.particles, 0.0);  // the failed step's included
  std::ifstream f(dir / "rotor.csv");
  int rows = -1;  // the header
  for (std::string l; std::getline(f, l);) ++rows;
  EXPECT_EQ(rows, s.steps);
}

}  // namespace
}  // namespace rw::panel
