// The coupled solver on a reduced HART II case (2 blades, 4 x 6 panels, 20 deg steps, 5 beam
// elements): schedule, periodicity, outputs, static consistency and restart.
#include "cpu/coupling/coupled_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/case_reader.hpp"
#include "common/units.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"
#include "cpu/coupling/coupled_io.hpp"
#include "reduced_case.hpp"
#include "tests/acoustics/csv_table.hpp"

namespace rw::coupling {
namespace {

namespace fs = std::filesystem;

using test::all_rows;
using test::columns_of;
using test::fresh_dir;
using test::reduced_hart2;

// What every reduced case must show after 4 revolutions: the change per revolution falls, and
// from the second change on (full loads, free wake) at least at the decay of the lag mode, the
// slowest part of the transient: exp(-2 pi zeta w_lag / Omega) = 0.87 per revolution at the
// default 2 % (0.81 for the discrete scheme at these steps). The trim's control steps re-excite
// the solution, but they shrink every revolution as the controller converges, so they cannot hold
// the contraction back. periodicity_run_test.cpp checks the lag decay itself, untrimmed. And
// every output is there: rows for every step, blade and station, the trim history, the
// checkpoint, and every microphone group's levels and histories.
// Rows of a numeric table, or 0 if any cell is not a finite number.
std::size_t finite_rows(const fs::path& csv) {
  const auto rows = acoustics::test::read_csv_table(csv.string());
  for (const auto& row : rows)
    for (double x : row)
      if (!std::isfinite(x)) return 0;
  return rows.size();
}

void expect_periodic_and_complete(const Case& c, const fs::path& out, const CoupledRunSummary& s) {
  for (double d : s.periodicity_changes) std::printf("[ info ] change %.4g\n", d);
  std::printf(
      "[ info ] thrust %.1f N, tip flap mean %.4f m p2p %.4f m, torsion %.3f deg, particles %zu, "
      "%.1f s\n",
      s.thrust_N, s.tip_flap_mean_m, s.tip_flap_p2p_m, to_deg(s.tip_torsion_mean_rad), s.particles,
      s.wall_s);
  EXPECT_TRUE(s.divergence.empty()) << s.divergence;
  EXPECT_EQ(s.steps, 72);
  const std::vector<double>& d = s.periodicity_changes;
  ASSERT_EQ(d.size(), 3u);
  for (std::size_t k = 1; k < d.size(); ++k) EXPECT_LT(d[k], d[k - 1]);
  const double w_lag = AeroelasticSolver(c, Backend::cpu).lag_frequency() / c.operating.omega;
  EXPECT_LT(d[2], std::exp(-2.0 * pi * 0.02 * w_lag) * d[1]);
  const std::size_t stations = c.discretisation.spanwise_panels;
  EXPECT_EQ(all_rows(out / "rotor.csv").size(), 72u * columns_of(out / "rotor.csv"));
  EXPECT_EQ(all_rows(out / "tip_deflection.csv").size(), 72u * 2 * 6);
  EXPECT_EQ(all_rows(out / "loads.csv").size(), 72u * 2 * stations * 12);
  EXPECT_GE(all_rows(out / "trim.csv").size(), 9u);
  EXPECT_TRUE(fs::exists(out / "checkpoint.rwcp"));
  EXPECT_TRUE(fs::exists(out / "noise" / "summary.json"));
  ASSERT_EQ(s.noise.size(), c.acoustics.observers.size());
  for (std::size_t g = 0; g < s.noise.size(); ++g) {
    const ObserverGroup& o = c.acoustics.observers[g];
    const std::size_t mics = std::size_t(o.count_u) * o.count_v;
    const fs::path dir = out / "noise" / o.name;
    EXPECT_EQ(s.noise[g].observers, int(mics)) << o.name;
    EXPECT_EQ(finite_rows(dir / "levels.csv"), mics) << o.name;
    for (std::size_t k = 0; k < mics; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "obs%04zu.csv", k);
      EXPECT_EQ(finite_rows(dir / "histories" / name), 64u) << o.name << " " << name;
    }
    EXPECT_GT(s.noise[g].max_oaspl_db, 40.0) << o.name;
    // 18 source frames per revolution (20 deg steps) and 2 blades: BPF harmonics up to 18 / 2 /
    // 2 = 4 exist (the 64 observer samples alone would allow 16); BVISPL (6-40) is empty.
    EXPECT_EQ(s.noise[g].bpf_harmonics_resolved, 4) << o.name;
  }
}

TEST(CoupledRun, ReducedHart2RampsBecomesPeriodicAndWritesEverything) {
  const Case c = reduced_hart2(4.0);
  const fs::path out = fresh_dir("full");
  const CoupledRunSummary s = run_coupled(c, Backend::cpu, out);
  // Measured: changes 3.1, 0.98, 0.66 (the last two a factor 0.68 apart).
  expect_periodic_and_complete(c, out, s);
  // Loads ramped linearly over the first revolution (18 steps), then full.
  const std::vector<double> rot = all_rows(out / "rotor.csv");
  const std::size_t nc = columns_of(out / "rotor.csv");
  ASSERT_EQ(rot.size(), 72 * nc);
  EXPECT_DOUBLE_EQ(rot[nc - 1], 0.0);
  EXPECT_NEAR(rot[9 * nc + nc - 1], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(rot[30 * nc + nc - 1], 1.0);
  // Summary means: those of rotor.csv over the last revolution (the same values, summed in the
  // same order, so equal to rounding); CP = P / (rho A (Omega R)^3) = Q Omega / (.. Omega R) = CQ.
  const struct {
    const char* name;
    double value;
    std::size_t column;
  } means[] = {{"CT", s.ct, 5},
               {"CQ", s.cq, 6},
               {"CP", s.cp, 7},
               {"Fx", s.hub_force_N[0], 8},
               {"Mx", s.hub_moment_N_m[0], 11},
               {"Mz", s.hub_moment_N_m[2], 13}};
  for (const auto& m : means) {
    double mean = 0.0;
    for (std::size_t k = 54; k < 72; ++k) mean += rot[k * nc + m.column] / 18.0;
    EXPECT_NEAR(m.value, mean, 1e-12 * std::abs(mean)) << m.name;
  }
  EXPECT_GT(s.cq, 0.0);
  EXPECT_NEAR(s.cp, s.cq, 1e-12 * s.cq);
  EXPECT_GT(s.thrust_N, 300.0);
  // The trim's residual of the last revolution, from those means: the thrust relative to its
  // target, the moments to the tolerance's share of thrust times radius, over the tolerance.
  const TrimTarget& tt = *c.operating.trim;
  const double scale = tt.thrust * c.rotor.radius;
  const double residual = std::max({std::abs(s.thrust_N - tt.thrust) / tt.thrust,
                                    std::abs(s.hub_moment_N_m[0] - tt.roll_moment) / scale,
                                    std::abs(s.hub_moment_N_m[1] - tt.pitch_moment) / scale}) /
                          tt.tolerance;
  EXPECT_NEAR(s.last_residual, residual, 1e-12 * residual);
  // Flap relative to the 2.5 deg precone line: thrust (~830 N a blade) cones the blade to about
  // T (2/3 R) / (m Omega^2 R^3 / 3) = 2.1 deg, so the tip sits about (2.1 - 2.5) deg x 1.56 m
  // = -0.011 m below it, give or take the flexible root and the 1/rev flapping.
  EXPECT_GT(s.tip_flap_mean_m, -0.04);
  EXPECT_LT(s.tip_flap_mean_m, 0.02);
  EXPECT_GT(s.tip_flap_p2p_m, 1e-3);
}

// HELINOISE case 1333 (the paper's Table 1 and 2 blade, its twist and pitch axis, no precone),
// reduced like HART II, with both its microphone groups: the plane and the transverse line.
TEST(CoupledRun, ReducedHelinoise1333BecomesPeriodicAndWritesEverything) {
  const Case c = test::reduced_bo105("helinoise_1333.yaml", 4.0);
  ASSERT_EQ(c.acoustics.observers.size(), 2u);
  const fs::path out = fresh_dir("helinoise");
  const CoupledRunSummary s = run_coupled(c, Backend::cpu, out);
  // Measured: changes 0.70, 0.54, 0.22; thrust 1590 N, tip flap mean 41 mm.
  expect_periodic_and_complete(c, out, s);
  // Trimmed towards half the case's 3300 N; the trim's own convergence is TrimController's test.
  EXPECT_GT(s.thrust_N, 0.5 * c.operating.trim->thrust);
  EXPECT_LT(s.thrust_N, 1.5 * c.operating.trim->thrust);
  // No precone: the thrust (825 N a blade) cones the tip up by about T (2/3 R) / (m Omega^2 R^3 /
  // 3) = 2.1 deg x 1.56 m = 0.06 m, less the flexible root's share.
  EXPECT_GT(s.tip_flap_mean_m, 0.01);
  EXPECT_LT(s.tip_flap_mean_m, 0.1);
}

// The trim met under the prescribed wake, the free wake then moves the rotor off its target; the
// trim taken up again after a revolution of free wake brings the last revolution back towards it.
// Held, the controls stay where the prescribed wake left them. A restart from the checkpoint of
// the revolution that met the trim ends as the uninterrupted run, bitwise.
TEST(CoupledRun, TrimTakenUpAgainInTheFreeWake) {
  Case c = reduced_hart2(8.0);
  c.acoustics.enabled = false;
  c.schedule.wake_start_revolution = 5.0;
  // Tight enough that the free wake's move shows: at 0.05 the estimate's advance-ratio terms
  // leave the held run within tolerance to the end.
  c.operating.trim->tolerance = 0.02;
  const fs::path held_dir = fresh_dir("trim_held"), again_dir = fresh_dir("trim_again");
  ASSERT_FALSE(c.operating.trim->free_wake_retrim_after);  // held by default
  const CoupledRunSummary held = run_coupled(c, Backend::cpu, held_dir);
  c.operating.trim->free_wake_retrim_after = 1.0;
  // Its one checkpoint, revolution 5's, the one that met the trim: the restart rebuilds the
  // trim from the records up to it and makes the relaxed free-wake update itself.
  c.schedule.checkpoint_every_revolutions = 5;
  const CoupledRunSummary again = run_coupled(c, Backend::cpu, again_dir);
  for (const auto* r : {&held, &again})
    std::printf("[ info ] %s: %zu records, last residual %.2f, thrust %.0f N, Mx %.0f, My %.0f\n",
                r == &held ? "held" : "again", r->trim_history.size(), r->last_residual,
                r->thrust_N, r->hub_moment_N_m[0], r->hub_moment_N_m[1]);
  // Measured: met at revolution 5 (the last prescribed one) with residual 0.79; held, the last
  // revolution reads 0.98 (thrust 1682 N against 1650); taken up again, revolution 6 reads 1.27
  // and takes half a Newton step (operating.trim.free_wake_retrim_relaxation), and the last reads
  // 0.56 (0.34 after a full step).
  const auto first_met = [](const CoupledRunSummary& r) {
    std::size_t k = 0;
    while (k < r.trim_history.size() && r.trim_history[k].residual >= 1.0) ++k;
    return k;
  };
  // Held: nothing after the revolution that met the trim.
  ASSERT_LT(first_met(held), held.trim_history.size());
  EXPECT_EQ(first_met(held) + 1, held.trim_history.size());
  // Again: revolution 6 checked and updated; not 7, whose update would move the controls in the
  // last revolution.
  EXPECT_EQ(first_met(again), first_met(held));
  ASSERT_EQ(again.trim_history.size(), held.trim_history.size() + 1);
  EXPECT_GE(again.trim_history.back().residual, 1.0);
  EXPECT_LT(again.last_residual, 0.75 * held.last_residual);
  EXPECT_LT(again.last_residual, 1.0);
  // Half a step, not a whole one: the whole step leaves 0.34.
  EXPECT_GT(again.last_residual, 0.45);

  // Restarted from revolution 5's checkpoint in a copy of the run's folder, to the end.
  const fs::path part = fresh_dir("trim_part");
  fs::copy(again_dir, part, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  fs::copy_file(part / "checkpoint.rwcp", part / "cp5.rwcp");
  const CoupledRunSummary resumed = run_coupled(c, Backend::cpu, part, {}, part / "cp5.rwcp");
  EXPECT_EQ(resumed.start_step, 5 * 18);
  EXPECT_EQ(resumed.controls.vec(), again.controls.vec());
  EXPECT_EQ(resumed.trim_history.size(), again.trim_history.size());
  EXPECT_EQ(resumed.last_residual, again.last_residual);
  for (const char* f : {"rotor.csv", "tip_deflection.csv", "trim.csv"})
    EXPECT_EQ(all_rows(part / f), all_rows(again_dir / f)) << f;
}

// operating.trim.free_wake_retrim_hold spaces the free-wake updates: held for two revolutions,
// the trim taken up after half a revolution of free wake (from revolution 5) checks the first
// revolution to end after it, 6, then 8, not 7, nor 9, the revolution before the last.
TEST(CoupledRun, FreeWakeRetrimHoldSpacesTheChecks) {
  Case c = reduced_hart2(10.0);
  c.acoustics.enabled = false;
  c.schedule.wake_start_revolution = 5.0;
  c.operating.trim->tolerance = 0.05;
  c.operating.trim->free_wake_retrim_after = 0.5;
  c.operating.trim->free_wake_retrim_hold = 2;
  const fs::path out = fresh_dir("trim_hold");
  const CoupledRunSummary s = run_coupled(c, Backend::cpu, out);
  const double period = 2.0 * std::numbers::pi / c.operating.omega;
  std::vector<int> checked;
  for (const auto& row : acoustics::test::read_csv_table((out / "trim.csv").string()))
    checked.push_back(static_cast<int>(std::lround(row[0] / period)));
  const auto met = std::find_if(s.trim_history.begin(), s.trim_history.end(),
                                [](const TrimRecord& r) { return r.residual < 1.0; });
  ASSERT_NE(met, s.trim_history.end());
  const std::size_t first_met = met - s.trim_history.begin();
  ASSERT_EQ(checked.size(), s.trim_history.size());
  ASSERT_EQ(checked.size(), first_met + 3);
  EXPECT_LE(checked[first_met], 5);
  EXPECT_EQ(checked[first_met + 1], 6);
  EXPECT_EQ(checked[first_met + 2], 8);
}

// A run stopped after its checkpoint at revolution 2 and restarted from it ends where the
// uninterrupted run ends, bitwise: loads, deflections and trim.
TEST(CoupledRun, RestartReproducesTheUninterruptedRun) {
  const Case c = reduced_hart2(3.0);
  const fs::path full = fresh_dir("ref"), part = fresh_dir("part");
  const CoupledRunSummary whole = run_coupled(c, Backend::cpu, full);
  // Two revolutions with a checkpoint after the first; the restart continues from it.
  Case one = c;
  one.schedule.revolutions = 2.0;
  run_coupled(one, Backend::cpu, part);
  const fs::path cp = part / "cp1.rwcp";
  fs::copy_file(part / "checkpoint.rwcp", cp);
  const CoupledRunSummary r = run_coupled(c, Backend::cpu, part, {}, cp);
  EXPECT_EQ(r.start_step, 18);
  ASSERT_EQ(r.noise.size(), 1u);
  EXPECT_EQ(r.noise[0].max_oaspl_db, whole.noise[0].max_oaspl_db);
  EXPECT_EQ(r.trim_history.size(), whole.trim_history.size());
  for (const char* f : {"rotor.csv", "tip_deflection.csv", "loads.csv", "trim.csv"}) {
    const std::vector<double> a = all_rows(full / f), b = all_rows(part / f);
    ASSERT_EQ(a.size(), b.size()) << f;
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
    EXPECT_EQ(worst, 0.0) << f;
  }
}

// Hover, no cyclic, no trim: after the transient the tip flap of the coupled solution equals the
// beam's own steady solution under the loads the coupling last applied (measured: 0.2 %; 5 %
// allows for the flap mode still ringing and for the loads changing over the revolution).
TEST(CoupledRun, HoverTipFlapMatchesTheBeamsStaticSolution) {
  Case c = reduced_hart2(3.0);
  c.operating.free_stream = 0.0;
  c.operating.shaft_angle = 0.0;
  // 10 deg collective: the lift, not the centrifugal relief of the precone, sets the flap.
  const double collective = to_rad(10.0);
  c.operating.pitch = PitchControl{collective, 0.0, 0.0, {}};
  c.operating.trim.reset();
  c.acoustics.enabled = false;
  // A hover wake steady enough to compare with a static solution needs 10 deg steps and
  // overlapping particle cores on this coarse sheet (at 20 deg the loads still wander by tens of
  // percent from one revolution to the next); free wake from the start.
  c.discretisation.azimuth_step = to_rad(10.0);
  c.wake.core_size_factor = 2.0;
  c.schedule.wake_start_revolution = 0.0;
  AeroelasticSolver s(c, Backend::cpu);
  // The flap mode (1.3/rev, aerodynamically damped) rings after the impulsive start: compare the
  // mean over the last revolution with the static solution under the last applied loads.
  const int per_rev = 36, revolutions = 4;
  double coupled = 0.0;
  while (s.steps() < per_rev * revolutions) {
    s.advance();
    if (s.steps() > per_rev * (revolutions - 1)) coupled += s.tip(0).flap_m / per_rev;
  }
  beam::BeamModel m = beam_model(c);
  m.pitch = s.frames().beam_angle(collective);
  beam::BladeStructure beam(m);
  beam.set_element_loads(s.applied_loads(0));
  beam.steady(4);
  const double stat =
      tip_deflection(station_deflection(beam, s.frames(), c.rotor.radius, collective, 0.0),
                     s.frames())
          .flap_m;
  std::printf("[ info ] hover tip flap: coupled %.5f m, beam static %.5f m\n", coupled, stat);
  EXPECT_GT(stat, 1e-3);
  EXPECT_NEAR(coupled, stat, 0.05 * std::abs(stat));
}

}  // namespace
}  // namespace rw::coupling

namespace rw::coupling {
namespace {

// A run whose wake diverges keeps what it computed: the stretching guard set to 1 (any particle
// stronger than the strongest released) stops it within a few steps of the free wake, and the
// summary says why and names the particle, with the steps done, their timings, every row of
// rotor.csv and a ParaView snapshot of the stopped state.
TEST(CoupledRun, DivergedRunKeepsItsSummaryAndOutputs) {
  Case c = reduced_hart2(4.0);
  c.wake.max_stretch = 1.0;
  const fs::path out = fresh_dir("diverged");
  const CoupledRunSummary s = run_coupled(c, Backend::cpu, out);
  std::printf("[ info ] stopped after %d steps: %s\n", s.steps, s.divergence.c_str());
  ASSERT_FALSE(s.divergence.empty());
  EXPECT_NE(s.divergence.find("times the strongest particle released"), std::string::npos);
  EXPECT_NE(s.divergence.find("Strongest particle: "), std::string::npos);
  EXPECT_EQ(s.divergence.find("snapshot of the stopped state was not written"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "vtk" / "diverged_wake.vtp"));
  EXPECT_TRUE(fs::exists(out / "vtk" / "diverged_blades.vtp"));
  EXPECT_GT(s.steps, 0);
  EXPECT_LT(s.steps, 72);
  EXPECT_GT(s.timings.panel.particles, 0.0);
  EXPECT_GT(s.wall_s, 0.0);
  EXPECT_EQ(all_rows(out / "rotor.csv").size(), s.steps * columns_of(out / "rotor.csv"));
}

// The full HART II case's inputs (4 blades, 10 x 30 panels, 20 beam elements, 1 deg steps) set
// up the coupled solver and take its first steps.
TEST(CoupledRun, FullHart2CaseStarts) {
  const Case c = read_case(std::string(RW_SOURCE_DIR) + "/cases/hart2_baseline.yaml").data;
  AeroelasticSolver s(c, Backend::cpu);
  for (const auto& m : s.beam(0).modes(6))
    std::printf("[ info ] mode %.3f/rev flap %.2f lag %.2f torsion %.2f\n",
                m.frequency / c.operating.omega, m.flap_share, m.lag_share, m.torsion_share);
  EXPECT_EQ(s.steps_per_revolution(), 360);
  // Soft in plane: the first lag mode lies below 1.5/rev (1.15/rev with the Table 2 data).
  EXPECT_GT(s.lag_frequency(), 0.5 * c.operating.omega);
  EXPECT_LT(s.lag_frequency(), 1.5 * c.operating.omega);
  for (int k = 0; k < 2; ++k) s.advance();
  EXPECT_TRUE(std::isfinite(s.tip(0).flap_m));
  std::printf("[ info ] HART II lag frequency %.3f/rev, centrifugal tip flap %.4f m\n",
              s.lag_frequency() / c.operating.omega, s.tip(0).flap_m);
}

}  // namespace
}  // namespace rw::coupling
