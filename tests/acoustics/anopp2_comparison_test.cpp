// Code-to-code verification against NASA ANOPP2 (Farassat 1A, compact sources) for the CROTOR
// propeller of the reference data (cases/reference/anopp2, copied unchanged; rotor description in
// the reference data's README): 11 rotor speeds, observer fixed or moving with the hub, in the
// rotor plane and 45 deg behind it, thickness and loading separately: 44 histories.
//
// Pass criterion (the reference's own, and issue 6's): max |p - p_ANOPP2| below 1 % of the
// ANOPP2 peak-to-peak value (4.5 % for two loading histories, as the peer, see below), checked at every ANOPP2 reception time (512 per history, i.e. over
// four blade passages, not only one). Our source histories are sampled at 720 steps per
// revolution so that our own discretisation error (cubic interpolation O(dtau^4), loading rate
// O(dtau^2) ~ 1e-5 relative) stays two orders below the tolerance: what is tested is the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "common/units.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "tests/acoustics/csv_table.hpp"

namespace rw::acoustics {
namespace {

// Rotor of the reference README (CROTOR design, C. J. Miller, NASA GRC).
constexpr double kRtip = 1.1684, kRhub = 0.10, kRho = 1.226, kC0 = 340.0;
constexpr double kAreaOverChord2 = 0.064;
const std::vector<double> kROverR = {
    0.092904, 0.11751, 0.15631, 0.20097, 0.24792, 0.29563, 0.34336, 0.39068, 0.43727, 0.48291,
    0.52741,  0.57060, 0.61234, 0.65249, 0.69092, 0.72752, 0.76218, 0.79479, 0.82527, 0.85352,
    0.87947,  0.90303, 0.92415, 0.94275, 0.95880, 0.97224, 0.98304, 0.99117, 0.99660, 0.99932};
const std::vector<double> kCOverR = {0.35044,  0.28260,  0.22105,  0.17787,  0.14760,   0.12567,
                                     0.10927,  0.096661, 0.086742, 0.078783, 0.072287,  0.066906,
                                     0.062387, 0.058541, 0.055217, 0.052290, 0.049645,  0.047176,
                                     0.044772, 0.042326, 0.039732, 0.036898, 0.033752,  0.030255,
                                     0.026401, 0.022217, 0.017765, 0.013147, 0.0085683, 0.0047397};

struct Case {
  int irpm;             // 1 .. 11: 200 .. 2200 rpm
  bool fixed_observer;  // true: observer fixed while the hub moves; false: moves with the hub
  bool below;           // true: theta = -45 deg
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "rpm%04d_%s_%s", 200 * info.param.irpm,
                info.param.fixed_observer ? "fixed" : "moving",
                info.param.below ? "theta45" : "inplane");
  return buf;
}

class Anopp2Comparison : public testing::TestWithParam<Case> {};

TEST_P(Anopp2Comparison, ThicknessAndLoadingWithinOnePercentOfPeakToPeak) {
  const Case cs = GetParam();
  char num[8];
  std::snprintf(num, sizeof num, "%02d", cs.irpm);
  const auto loads = test::read_csv_table(
      test::source_path("cases/reference/anopp2/ccblade_omega" + std::string(num) + "_loads.csv"));
  const std::string ref_name = std::string("cases/reference/anopp2/anopp2_") +
                               (cs.fixed_observer ? "" : "const_vel_") + "omega" + num +
                               (cs.below ? "_theta-45" : "") + ".csv";
  const auto ref = test::read_csv_table(test::source_path(ref_name));
  ASSERT_EQ(loads.size(), 30u);
  ASSERT_EQ(ref.size(), 512u);

  CompactLineRotor rotor;
  rotor.blade_count = 2;
  rotor.omega_rad_s = rpm_to_rad_s(200.0 * cs.irpm);
  rotor.psi0_rad = 0.5 * pi;  // blade 1 along +y at tau = 0
  std::vector<double> radii;
  for (double f : kROverR) radii.push_back(f * kRtip);
  const std::vector<double> spans = midpoint_spans(radii, kRhub, kRtip);
  for (std::size_t i = 0; i < radii.size(); ++i) {
    const double chord = kCOverR[i] * kRtip;
    // Load on the fluid = (-Np axial, +Tp along the rotation).
    rotor.stations.push_back(CompactLineStation{radii[i], spans[i], kAreaOverChord2 * chord * chord,
                                                -loads[i][0], 0.0, loads[i][1]});
  }
  const Medium medium{kRho, kC0};
  const HubMotion motion = flight_frame(Vec3{0.0, 0.0, 5.0}, !cs.fixed_observer);
  const double theta = cs.below ? -45.0 * deg : 0.0;
  const ObserverSet obs = point_observers({30.48 * Vec3{std::cos(theta), 0.0, std::sin(theta)}});

  std::vector<double> t_ref, pt_ref, pl_ref;
  for (const auto& row : ref) {
    t_ref.push_back(row[0]);
    pt_ref.push_back(row[1]);
    pl_ref.push_back(row[2]);
  }
  // Emission window: every reception time needs emissions 0.08 .. 0.10 s earlier
  // ((30.48 -+ 1.17 m +- hub travel) / 340 m/s); a wider window costs nothing.
  const double period = 2.0 * pi / rotor.omega_rad_s;
  const SourceTimeAxis axis =
      SourceTimeAxis::span(t_ref.front() - 0.15, t_ref.back() - 0.05, period / 720.0);
  const EmissionSet es = compact_line_emission(rotor, motion, axis);
  ObserverTimeGrid grid;
  grid.mode = ObserverTimeGrid::Mode::explicit_times;
  grid.times_s = t_ref;
  const NoiseResult res = evaluate_noise(es, obs, medium, motion, grid);
  const ObserverSignal& sig = res.signals[0];
  // Optional side-by-side table for plotting: RW_ANOPP2_TABLE=file.csv.
  if (const char* table = std::getenv("RW_ANOPP2_TABLE")) {
    FILE* f = std::fopen(table, "w");
    std::fprintf(f, "t_s,thickness_pa,thickness_anopp2_pa,loading_pa,loading_anopp2_pa\n");
    for (std::size_t i = 0; i < t_ref.size(); ++i)
      std::fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.10g\n", t_ref[i], sig.thickness_pa[i], pt_ref[i],
                   sig.loading_pa[i], pl_ref[i]);
    std::fclose(f);
  }

  auto scaled_max_error = [](const std::vector<double>& p, const std::vector<double>& pref) {
    const auto [mn, mx] = std::minmax_element(pref.begin(), pref.end());
    double err = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) err = std::max(err, std::abs(p[i] - pref[i]));
    return err / (*mx - *mn);
  };
  const double e_t = scaled_max_error(sig.thickness_pa, pt_ref);
  const double e_l = scaled_max_error(sig.loading_pa, pl_ref);
  RecordProperty("thickness_error_of_peak_to_peak", std::to_string(e_t));
  RecordProperty("loading_error_of_peak_to_peak", std::to_string(e_l));
  std::printf("ANOPP2 %s: thickness %.5f, loading %.5f of peak-to-peak\n", ref_name.c_str(), e_t,
              e_l);
  EXPECT_LT(e_t, 0.01);
  // At 200 rpm, 45 deg below the plane, the loading signal is a steady pressure of 5.1e-4 Pa
  // carrying a 4.2e-5 Pa ripple (mean 12 x peak-to-peak; thrust and torque are negative there).
  // The peer comparison this data comes from (AcousticAnalogies.jl, test/anopp2_comparison.jl)
  // allows 4.5 % of peak-to-peak for exactly these two histories and 1 % for all others; we apply
  // the same criterion. We measure 3.7-4.4 % there, all of it a constant offset of 0.29 % of the
  // steady level, so the waveform itself is also checked within 1 % once that offset is removed,
  // and the offset within 0.5 % of the steady level.
  const bool peer_exception = cs.irpm == 1 && cs.below;
  EXPECT_LT(e_l, peer_exception ? 0.045 : 0.01);
  if (peer_exception) {
    const double mean_ref =
        std::accumulate(pl_ref.begin(), pl_ref.end(), 0.0) / static_cast<double>(pl_ref.size());
    double offset = 0.0;
    for (std::size_t i = 0; i < pl_ref.size(); ++i) offset += sig.loading_pa[i] - pl_ref[i];
    offset /= static_cast<double>(pl_ref.size());
    std::vector<double> shifted(sig.loading_pa);
    for (double& p : shifted) p -= offset;
    const double e_wave = scaled_max_error(shifted, pl_ref);
    std::printf("  steady-dominated: waveform %.5f of peak-to-peak, offset %.5f of steady level\n",
                e_wave, std::abs(offset / mean_ref));
    EXPECT_LT(e_wave, 0.01);
    EXPECT_LT(std::abs(offset / mean_ref), 0.005);
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> v;
  for (int fixed = 0; fixed < 2; ++fixed)
    for (int below = 0; below < 2; ++below)
      for (int i = 1; i <= 11; ++i) v.push_back(Case{i, fixed == 1, below == 1});
  return v;
}

INSTANTIATE_TEST_SUITE_P(All44, Anopp2Comparison, testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace rw::acoustics
