// The noise job (`rotorwake noise JOB.yaml --out DIR`): the UH-1H hover thickness case runs end to
// end and writes what users read; its numbers equal a direct library evaluation; bad input names
// file, line and key.
#include "cpu/acoustics/noise_job.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/error.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/rigid_blade_surface.hpp"
#include "tests/acoustics/csv_table.hpp"

namespace rw::acoustics {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const std::string d = std::string(RW_BINARY_DIR) + "/acoustics_test_output/" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

TEST(NoiseJob, Uh1hHoverThicknessWritesHistoriesLevelsAndPlots) {
  const std::string out = scratch("uh1h_hover");
  const auto summaries =
      run_noise_job_summary(test::source_path("cases/noise/uh1h_hover_thickness.yaml"), out);
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_TRUE(fs::exists(out + "/summary.json"));
  EXPECT_TRUE(fs::exists(out + "/noise.resolved.yaml"));
  const std::string g = out + "/inplane_3R";
  for (const char* f : {"/histories/obs0000.csv", "/spectra.csv", "/levels.csv",
                        "/bpf_harmonics.csv", "/observers.json"})
    EXPECT_TRUE(fs::exists(g + f)) << f;

  // The job's history equals the library evaluated directly with the same description.
  RigidBladeRotor b;
  b.blade_count = 2;
  b.radius_m = 1.045;
  b.root_cutout_m = 0.157;
  b.chord_m = 0.0762;
  b.thickness_ratio = 0.12;
  b.omega_rad_s = 2736.6 * 2.0 * 3.14159265358979323846 / 60.0;
  b.chordwise_panels = 16;
  b.spanwise_panels = 40;
  const Medium medium{1.225, 340.3};
  const HubMotion still = flight_frame(Vec3{}, true);
  const EmissionSet es = surface_emission(rigid_blade_history(b, 720), medium, still, true, false);
  ObserverTimeGrid grid;
  grid.n_samples = 2048;
  const NoiseResult direct =
      evaluate_noise(es, point_observers({Vec3{3.229, 0.0, 0.0}}), medium, still, grid);
  const auto hist = test::read_csv_table(g + "/histories/obs0000.csv");
  ASSERT_EQ(hist.size(), 2048u);
  double pmin = 0.0;
  for (std::size_t i = 0; i < hist.size(); ++i) {
    // Written with 10 significant digits.
    EXPECT_NEAR(hist[i][1], direct.signals[0].thickness_pa[i],
                1e-8 * std::abs(direct.signals[0].thickness_pa[i]) + 1e-12);
    EXPECT_EQ(hist[i][2], 0.0);  // no loading in a thickness-only job
    pmin = std::min(pmin, hist[i][1]);
  }
  // Thickness noise in the rotor plane is a negative pulse per blade passage.
  EXPECT_LT(pmin, 0.0);

  std::ifstream js(out + "/summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  EXPECT_EQ(j["groups"].size(), 2u);
  EXPECT_NE(j["formulation"].get<std::string>().find("quadrupole not included"), std::string::npos);
  EXPECT_NEAR(j["groups"][0]["bpf_hz"].get<double>(), 2.0 * 2736.6 / 60.0, 1e-9);
}

// The ANOPP2 rotor as a noise job (compact-line file, carried observers): its written
// one-revolution histories, extended periodically and interpolated (periodic cubic Lagrange) at the
// ANOPP2 reception times, agree with ANOPP2's const_vel 2200 rpm histories within 1 % of
// peak-to-peak (the library path is checked over all 44 histories in anopp2_comparison_test.cpp).
TEST(NoiseJob, Anopp2RotorJobMatchesAnopp2) {
  const std::string out = scratch("anopp2_job");
  run_noise_job(test::source_path("cases/noise/anopp2_rotor_2200rpm.yaml"), out);
  const double period = 60.0 / 2200.0;
  const char* refs[] = {"anopp2_const_vel_omega11.csv", "anopp2_const_vel_omega11_theta-45.csv"};
  for (int o = 0; o < 2; ++o) {
    const auto hist = test::read_csv_table(out + "/anopp2_observers/histories/obs000" +
                                           std::to_string(o) + ".csv");
    const auto ref = test::read_csv_table(test::source_path("cases/reference/anopp2/") + refs[o]);
    const int n = static_cast<int>(hist.size());
    const double t0 = hist[0][0], dt = period / n;
    for (int col = 1; col <= 2; ++col) {  // thickness, loading
      double mn = 1e300, mx = -1e300, err = 0.0;
      for (const auto& row : ref) {
        double u = (row[0] - t0) / dt;
        u -= n * std::floor(u / n);
        const int j = static_cast<int>(std::floor(u));
        const double x = u - j;
        const double w[4] = {-x * (x - 1) * (x - 2) / 6, (x + 1) * (x - 1) * (x - 2) / 2,
                             -(x + 1) * x * (x - 2) / 2, (x + 1) * x * (x - 1) / 6};
        double p = 0.0;
        for (int q = 0; q < 4; ++q) p += w[q] * hist[((j - 1 + q) % n + n) % n][col];
        err = std::max(err, std::abs(p - row[col]));
        mn = std::min(mn, row[col]);
        mx = std::max(mx, row[col]);
      }
      EXPECT_LT(err / (mx - mn), 0.01) << refs[o] << (col == 1 ? " thickness" : " loading");
    }
  }
}

TEST(NoiseJob, MisspelledKeyIsRejectedWithFileLineAndKey) {
  const std::string d = scratch("bad_key");
  const std::string job =
      write_file(d, "job.yaml",
                 "medium: {density_kg_m3: 1.2}\n"
                 "rotor:\n  blades: 2\n  speed_rmp: 100\n"
                 "source: {type: rigid_blade, radius_m: 1, chord_m: 0.1, "
                 "thickness_ratio: 0.1}\n"
                 "frame: {type: flight}\n"
                 "observers: [{name: a, kind: point, position: [3, 0, 0]}]\n");
  try {
    run_noise_job(job, d + "/out");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("job.yaml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("speed_rpm"), std::string::npos) << msg;
  }
}

TEST(NoiseJob, BadObserverTripleAndCompactFileAreRejected) {
  const std::string d = scratch("bad_values");
  const std::string header =
      "radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m\n";
  write_file(d, "loads.csv", header + "0.5,0.1,1e-4,-10,0,1\n0.6,0.1,1e-4,-10,0,1\n");
  write_file(d, "loads_bad.csv", header + "0.5,0.1,1e-4,-10,0,1\n0.6,0.1,abc,-10,0,1\n");
  const std::string base =
      "rotor: {blades: 2, speed_rpm: 1000}\n"
      "source: {type: compact_line, file: loads.csv}\n"
      "frame: {type: flight}\n";
  const std::string job1 = write_file(
      d, "job1.yaml", base + "observers:\n  - {name: a, kind: point, position: [3, 0]}\n");
  try {
    run_noise_job(job1, d + "/out1");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("job1.yaml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("observers[0].position"), std::string::npos) << msg;
  }
  // A bad compact-line file: the error names the file, line 3 and the column.
  try {
    read_compact_line_csv(d + "/loads_bad.csv");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("loads_bad.csv:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("column 3"), std::string::npos) << msg;
  }
}

// Azimuth-resolved compact-line files: blocks of stations per azimuth; a non-uniform azimuth is
// rejected naming its line. Table values are reproduced at the table azimuths (interpolation
// through the nodes: exact up to round-off).
TEST(NoiseJob, AzimuthResolvedCompactLineFile) {
  const std::string d = scratch("azimuth_file");
  std::string text =
      "psi_deg,radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m\n";
  for (int m = 0; m < 8; ++m)
    for (int i = 0; i < 2; ++i)
      text += std::to_string(45 * m) + "," + std::to_string(0.5 + 0.2 * i) + ",0.2,1e-4," +
              std::to_string(-100.0 - 10.0 * m) + ",0," + std::to_string(5.0 + i) + "\n";
  const CompactLineRotor r = read_compact_line_file(write_file(d, "az.csv", text));
  ASSERT_EQ(r.stations.size(), 2u);
  ASSERT_EQ(r.loads_by_azimuth.size(), 8u);
  EXPECT_NEAR(section_load(r, 1, 3.0 * 0.25 * 3.14159265358979323846).f_axial_n_m, -130.0, 1e-9);
  EXPECT_NEAR(section_load(r, 1, 0.0).f_tangential_n_m, 6.0, 1e-12);
  std::string bad = text;
  bad.replace(bad.find("\n90,"), 4, "\n91,");
  try {
    read_compact_line_file(write_file(d, "bad.csv", bad));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:6"), std::string::npos) << e.what();
  }
}

TEST(NoiseJob, GroundFixedObserversOfMovingHubAreRejected) {
  const std::string d = scratch("aperiodic");
  const std::string job = write_file(
      d, "job.yaml",
      "rotor: {blades: 2, speed_rpm: 1000}\n"
      "source: {type: rigid_blade, radius_m: 1, chord_m: 0.1, thickness_ratio: 0.1}\n"
      "frame: {type: flight, hub_velocity_m_s: [30, 0, 0], observers_move_with_hub: false}\n"
      "observers: [{name: a, kind: point, position: [3, 0, 0]}]\n");
  try {
    run_noise_job(job, d + "/out");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("observers_move_with_hub"), std::string::npos);
  }
}

}  // namespace
}  // namespace rw::acoustics
