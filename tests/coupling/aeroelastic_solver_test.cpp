// Trim updates and checkpoints of the coupled solver on the reduced HART II case, a few steps
// into the load ramp (where loads, deflections and wake change every step, so any state a trim
// update or a restore lost or altered would show in the next step's loads).
#include "cpu/coupling/aeroelastic_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "common/units.hpp"
#include "reduced_case.hpp"

namespace rw::coupling {
namespace {

Case quiet_case() {
  Case c = test::reduced_hart2(1.0);
  c.acoustics.enabled = false;
  return c;
}

// What the next step's mesh and loads are made of, for exact comparisons.
struct Snapshot {
  std::vector<double> values;
  explicit Snapshot(AeroelasticSolver& s) {
    const panel::RotorLoads L = s.aero().rotor_loads();
    values = {s.time(),   s.load_time(), L.thrust,
              L.torque,   L.force.x,     L.force.y,
              L.moment.x, L.moment.y,    static_cast<double>(s.aero().wake()->count())};
    for (int b = 0; b < s.aero().blades(); ++b) {
      const TipDeflection t = s.tip(b);
      values.insert(values.end(), {t.flap_m, t.lag_m, t.torsion_rad});
      for (double g : s.aero().gamma(b)) values.push_back(g);
    }
  }
};

constexpr int kBefore = 4, kAfter = 4;  // steps before and after the update / checkpoint

std::vector<Snapshot> run_on(AeroelasticSolver& s, int steps) {
  std::vector<Snapshot> out;
  for (int k = 0; k < steps; ++k) {
    s.advance();
    out.emplace_back(s);
  }
  return out;
}

void expect_identical(const std::vector<Snapshot>& a, const std::vector<Snapshot>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].values.size(), b[k].values.size());
    for (std::size_t i = 0; i < a[k].values.size(); ++i)
      ASSERT_EQ(a[k].values[i], b[k].values[i]) << "step " << k << " value " << i;
  }
}

// A trim update with the controls already flown changes nothing: the panel solver keeps its
// state (bitwise, where the former re-seat moved the thrust by 0.9 %); the uninterrupted
// reference is the same solver without the update. A changed collective, moved at once, takes
// effect at the next step, in the panels' and the beams' pitch.
TEST(AeroelasticSolver, TrimUpdateKeepsThePanelState) {
  const Case c = quiet_case();
  ASSERT_GT(c.operating.trim->move_revolutions, 0.0);  // the update to the same controls moves
  Case at_once = c;
  at_once.operating.trim->move_revolutions = 0.0;
  AeroelasticSolver ref(c, Backend::cpu), same(c, Backend::cpu), up(at_once, Backend::cpu);
  run_on(ref, kBefore);
  run_on(same, kBefore);
  run_on(up, kBefore);
  same.set_controls(same.controls());
  TrimControls u = up.controls();
  u.collective += to_rad(1.0);
  up.set_controls(u);
  const std::vector<Snapshot> r = run_on(ref, kAfter), s = run_on(same, kAfter);
  expect_identical(r, s);
  up.advance();
  EXPECT_DOUBLE_EQ(up.controls().collective, u.collective);
  const double psi = up.aero().azimuth(0);
  const double t = up.aero().load_time();
  EXPECT_NEAR(up.aero().kinematics().pitch(psi, t) - ref.aero().kinematics().pitch(psi, t),
              to_rad(1.0), 1e-15);
  // 1 deg more collective: blade element theory gives dT/T ~ dtheta / (theta - phi)_0.75, about
  // 1/5 at an effective angle of 5 deg (measured: 18 %); at least 5 % more shows the new pitch
  // reached the panels at the first step.
  std::printf("[ info ] thrust after +1 deg collective %.2f N, without %.2f N\n",
              up.aero().rotor_loads().thrust, r.front().values[2]);
  EXPECT_GT(up.aero().rotor_loads().thrust, 1.05 * r.front().values[2]);
}

// Checkpoint after a few steps (mid-revolution, mid-ramp), restored into a fresh solver: the
// next steps equal those of the uninterrupted solver bitwise (strengths, pending line, markers,
// particles, clock, beams and the stretching guard's reference all come back; nothing is
// re-primed).
// `before` runs on the reference before the checkpoint (default: kBefore steps).
void expect_restore_continues(const Case& c,
                              const std::function<void(AeroelasticSolver&)>& before = {}) {
  AeroelasticSolver ref(c, Backend::cpu);
  if (before)
    before(ref);
  else
    run_on(ref, kBefore);
  Checkpoint cp;
  ref.save(cp);
  AeroelasticSolver back(c, Backend::cpu);
  back.restore(cp);
  EXPECT_EQ(back.steps(), ref.steps());
  EXPECT_EQ(back.time(), ref.time());
  // The stretching guard's reference too: rebuilt from the releases after the restart alone, it
  // would be 0 here and then that of one release, and could stop a wake the run let pass.
  EXPECT_GT(ref.aero().strongest_release(), 0.0);
  EXPECT_EQ(back.aero().strongest_release(), ref.aero().strongest_release());
  expect_identical(run_on(ref, kAfter), run_on(back, kAfter));
}

// Also with the linear load extrapolation, whose last transferred loads the checkpoint carries.
TEST(AeroelasticSolver, RestoreContinuesBitwise) {
  for (bool linear : {false, true}) {
    Case c = quiet_case();
    c.discretisation.linear_load_extrapolation = linear;
    expect_restore_continues(c);
  }
}

// A checkpoint taken while the controls move to a trim update (a quarter revolution, 4.5 steps
// here) restores the move: the restored solver flies the rest of it as the uninterrupted one.
TEST(AeroelasticSolver, RestoreInTheMiddleOfAControlMoveContinuesBitwise) {
  const Case c = quiet_case();
  ASSERT_GT(c.operating.trim->move_revolutions, 0.0);
  expect_restore_continues(c, [](AeroelasticSolver& s) {
    run_on(s, kBefore);
    TrimControls u = s.controls();
    u.collective += to_rad(1.0);
    u.cyclic_sin -= to_rad(0.5);
    s.set_controls(u);
    run_on(s, 2);
  });
}

// discretisation.load_extrapolation: linear. The beams receive 2 F_n - F_n-1 of the loads the
// panels transferred (damping off, so nothing else is added), F_0 at the first step.
TEST(AeroelasticSolver, LinearLoadExtrapolationUsesTheLastTwoSteps) {
  Case c = quiet_case();
  c.discretisation.linear_load_extrapolation = true;
  c.rotor.structure->lag_damping_ratio = 0.0;
  c.rotor.structure->torsion_damping_ratio = 0.0;
  AeroelasticSolver s(c, Backend::cpu);
  std::vector<beam::DistributedLoad> before;
  for (int n = 0; n < 4; ++n) {
    s.advance();
    const auto& now = s.transferred_loads(1);
    const auto& applied = s.applied_loads(1);
    ASSERT_EQ(now.size(), applied.size());
    for (std::size_t i = 0; i < now.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const double f =
            n == 0 ? now[i].force_dead[k] : 2.0 * now[i].force_dead[k] - before[i].force_dead[k];
        const double m =
            n == 0 ? now[i].moment_dead[k] : 2.0 * now[i].moment_dead[k] - before[i].moment_dead[k];
        EXPECT_EQ(applied[i].force_dead[k], f) << "step " << n << " element " << i;
        EXPECT_EQ(applied[i].moment_dead[k], m) << "step " << n << " element " << i;
      }
    if (n > 0) {
      EXPECT_NE(applied[3].force_dead[2], now[3].force_dead[2]);
    }
    before = now;
  }
}

// A checkpoint of the former layout (re-seat data, no panel state) is refused by name, not
// misread.
TEST(AeroelasticSolver, OldCheckpointFormatIsRefused) {
  const Case c = quiet_case();
  AeroelasticSolver s(c, Backend::cpu);
  Checkpoint old;
  old.put("steps", 18.0);
  try {
    s.restore(old);
    FAIL() << "an unmarked checkpoint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("older version"), std::string::npos) << e.what();
  }
}

// How far the damping part of the loads blade 0 received is from linear in the ratio, for runs
// at ratios 0, z and 2z: the worst |(l_2z - l_0) - 2 (l_z - l_0)| and the largest |l_z - l_0| over
// the components `pick` reads (loads of one element to the values compared).
struct Linearity {
  double worst = 0.0, largest = 0.0;
};
template <class Pick>
Linearity damping_linearity(AeroelasticSolver& off, AeroelasticSolver& one, AeroelasticSolver& two,
                            Pick pick) {
  const auto& l0 = off.applied_loads(0);
  const auto& l1 = one.applied_loads(0);
  const auto& l2 = two.applied_loads(0);
  Linearity out;
  for (std::size_t i = 0; i < l0.size(); ++i) {
    const auto a = pick(l0[i]), b = pick(l1[i]), c = pick(l2[i]);
    for (std::size_t k = 0; k < a.size(); ++k) {
      out.worst = std::max(out.worst, std::abs((c[k] - a[k]) - 2.0 * (b[k] - a[k])));
      out.largest = std::max(out.largest, std::abs(b[k] - a[k]));
    }
  }
  return out;
}

// The reduced case's solver with a damping ratio of the structure at 0, 0.02 and 0.04.
template <class Field>
std::array<std::unique_ptr<AeroelasticSolver>, 3> at_ratios(Field field) {
  Case c = quiet_case();
  std::array<std::unique_ptr<AeroelasticSolver>, 3> out;
  for (int k = 0; k < 3; ++k) {
    (*c.rotor.structure).*field = 0.02 * k;
    out[k] = std::make_unique<AeroelasticSolver>(c, Backend::cpu);
  }
  return out;
}

// The lag damping ratio comes from the case: 0 switches the damper off (no lag frequency is even
// looked for), and a larger ratio changes the lag loads the beam receives, in proportion.
TEST(AeroelasticSolver, LagDampingRatioComesFromTheCase) {
  const auto solvers = at_ratios(&SectionStructure::lag_damping_ratio);
  AeroelasticSolver &off = *solvers[0], &two = *solvers[1], &four = *solvers[2];
  EXPECT_EQ(off.lag_frequency(), 0.0);
  EXPECT_GT(two.lag_frequency(), 0.0);
  EXPECT_EQ(two.lag_frequency(), four.lag_frequency());
  // Step 1 starts at rest (no damping force); step 2 sees the lag velocity of step 1, identical
  // in all three runs, so the applied lag loads differ by 2 zeta omega m v: linear in zeta.
  for (AeroelasticSolver* s : {&off, &two, &four}) run_on(*s, 2);
  const auto [worst, largest] = damping_linearity(
      off, two, four, [](const auto& l) { return std::array<double, 1>{l.force_dead[1]}; });
  std::printf("[ info ] lag damping load %.3g N/m, linearity defect %.3g N/m\n", largest, worst);
  EXPECT_GT(largest, 0.0);
  // Linear to 1 ppm: the defect is the rounding of the differences, eps |load| ~ 1e-14 N/m for
  // loads of order 100 N/m (measured 2e-16 N/m against a damping load of 0.09 N/m).
  EXPECT_LT(worst, 1e-6 * largest);
}

// Torsion damping, like the lag's: 2 % of critical by default; its mode is the lowest with most
// of its motion in torsion. For this blade (GJ 250 N m^2, polar inertia 6.23e-4 kg m, 1.56 m from
// the root cutout) a clamped uniform shaft has (pi / 2L) sqrt(GJ / I11) = 638 rad/s, and rotation
// adds the propeller moment, sqrt(638^2 + Omega^2) = 647 rad/s (Omega 109.12 rad/s); within 3 %
// with five elements. At the first step the three runs share their state: the beam starts at rest
// while the bearing already turns with the cyclic, so it twists at minus the pitch rate against it,
// and the applied twisting moments differ by 2 zeta omega I11 times that rate: linear in zeta to
// rounding.
TEST(AeroelasticSolver, TorsionDampingRatioComesFromTheCase) {
  EXPECT_EQ(quiet_case().rotor.structure->torsion_damping_ratio, 0.02);
  const auto solvers = at_ratios(&SectionStructure::torsion_damping_ratio);
  AeroelasticSolver &off = *solvers[0], &two = *solvers[1], &four = *solvers[2];
  EXPECT_EQ(off.torsion_frequency(), 0.0);
  const double expected = std::hypot(0.5 * pi / 1.56 * std::sqrt(250.0 / 6.23e-4), 109.12);
  std::printf("[ info ] torsion mode %.1f rad/s (%.2f /rev), uniform shaft %.1f rad/s\n",
              two.torsion_frequency(), two.torsion_frequency() / 109.12, expected);
  EXPECT_NEAR(two.torsion_frequency(), expected, 0.03 * expected);
  EXPECT_EQ(two.torsion_frequency(), four.torsion_frequency());
  EXPECT_EQ(two.lag_frequency(), off.lag_frequency());
  for (AeroelasticSolver* s : {&off, &two, &four}) run_on(*s, 1);
  const auto [worst, largest] =
      damping_linearity(off, two, four, [](const auto& l) { return l.moment_dead; });
  std::printf("[ info ] torsion damping moment %.3g N m/m, linearity defect %.3g\n", largest,
              worst);
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(worst, 1e-6 * largest);
}

// The velocity the non-penetration condition uses at each collocation point (rotation, pitch and
// the beam's elastic velocities) is the rate of change of that point's position: compared with
// the central difference of the positions one step either side, along the panel normal. At 1 deg
// steps in the load ramp, where the blades flap and twist, the rigid rotation's difference error
// is (Omega dt)^2 / 6 of 218 m/s, 0.011 m/s, mostly in the rotor plane; measured 0.020 m/s,
// bound 0.05. Without the beam's velocities the worst is 2.7 m/s, with its angular velocity
// turned around 0.74 m/s.
TEST(AeroelasticSolver, CollocationVelocityIsTheRateOfItsPosition) {
  Case c = quiet_case();
  c.discretisation.azimuth_step = to_rad(1.0);
  AeroelasticSolver s(c, Backend::cpu);
  std::vector<std::vector<Vec3>> x, v, n;
  for (int k = 0; k < 120; ++k) {
    s.advance();
    const panel::SurfacePanels& p = s.aero().surface(0);
    x.push_back(p.colloc);
    v.push_back(p.body_vel);
    n.push_back(p.normal);
  }
  const double dt = s.aero().dt();
  double worst = 0.0, largest_change = 0.0;
  for (std::size_t k = 1; k + 1 < x.size(); ++k)
    for (std::size_t i = 0; i < x[k].size(); ++i) {
      const Vec3 fd = (x[k + 1][i] - x[k - 1][i]) * (0.5 / dt);
      worst = std::max(worst, std::abs(dot(v[k][i] - fd, n[k][i])));
      largest_change = std::max(largest_change, std::abs(dot(v[k][i] - v[0][i], n[k][i])));
    }
  std::printf(
      "[ info ] normal velocity against the difference of positions: %.3g m/s worst; "
      "it changes by up to %.3g m/s over the steps\n",
      worst, largest_change);
  EXPECT_LT(worst, 0.05);
}

}  // namespace
}  // namespace rw::coupling
