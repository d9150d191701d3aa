#include "cpu/coupling/trim_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.hpp"

namespace rw::coupling {
namespace {

// A nonlinear, cross-coupled stand-in for a hingeless rotor in forward flight: thrust grows with
// collective and lateral cyclic, and the hub moments respond to both cyclics with an azimuthal
// phase lag (the flap response of a stiff blade lags the pitch input by less than 90 deg).
RotorResponse model(const TrimControls& c) {
  const double lag = 0.35;  // rad
  const double t =
      6.0e4 * c.collective + 4.0e5 * c.collective * c.collective - 8.0e3 * c.cyclic_sin;
  const double roll =
      9.0e3 * (std::cos(lag) * c.cyclic_sin + std::sin(lag) * c.cyclic_cos) + 1.5e3 * c.collective;
  const double pitch = 9.0e3 * (std::cos(lag) * c.cyclic_cos - std::sin(lag) * c.cyclic_sin) +
                       2.0e4 * c.cyclic_cos * c.cyclic_cos;
  return {t, roll, pitch};
}

// The model's Jacobian without its cross coupling and quadratic terms, times `scale`.
Eigen::Matrix3d main_terms(double scale) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 0) = scale * 6.0e4;
  j(1, 2) = scale * 9.0e3;
  j(2, 1) = scale * 9.0e3;
  return j;
}

TEST(TrimController, ReachesTargetWithAPoorStartingJacobian) {
  const RotorResponse target{3300.0, 0.0, 0.0};
  // The starting Jacobian ignores the cross coupling and the quadratic term, and is 40 % low.
  const Eigen::Matrix3d j0 = main_terms(0.6);
  TrimController trim(target, {0.02, 0.0, 0.0}, j0, 1e-3, 3300.0 * 2.0);
  TrimControls c = trim.controls();
  int evaluations = 0;
  while (!trim.converged() && evaluations < 25) {
    c = trim.update(model(c));
    ++evaluations;
  }
  ASSERT_TRUE(trim.converged()) << "after " << evaluations << " evaluations";
  const RotorResponse r = model(trim.controls());
  EXPECT_LT(std::abs(r.thrust - 3300.0) / 3300.0, 1e-3);
  EXPECT_LT(std::abs(r.roll_moment), 1e-3 * 6600.0);
  EXPECT_LT(std::abs(r.pitch_moment), 1e-3 * 6600.0);
  EXPECT_LE(evaluations, 15);  // Broyden should need far fewer revolutions than a fixed Jacobian
  EXPECT_EQ(trim.history().size(), std::size_t(evaluations));
}

TEST(TrimController, StepsAreLimited) {
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity() * 1.0;  // absurdly soft rotor: huge raw step
  TrimController trim({3300.0, 0.0, 0.0}, {}, j, 1e-3, 6600.0, 0.01);
  const TrimControls next = trim.update({0.0, 0.0, 0.0});
  EXPECT_NEAR(std::abs(next.collective), 0.01, 1e-12);
}

// One revolution's scatter read as slope: the rotor is flown 2 deg more collective, but the wake
// makes that revolution's thrust come out 500 N below the last. The plain secant would give
// d(thrust)/d(collective) < 0 and flip the sign of det J; Powell's damping keeps
// det J_new >= 0.1 det J_old (the bound kPowellSigma) and applies only part of the correction.
// Exact responses need no damping.
TEST(TrimController, NoisyRevolutionCannotFlipTheJacobian) {
  const Eigen::Matrix3d j0 = main_terms(1.0);
  TrimController trim({3300.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, j0, 1e-3, 6600.0);
  const RotorResponse first = model(trim.controls());
  const TrimControls next = trim.update(first);
  const double det0 = trim.jacobian().determinant();
  RotorResponse noisy = model(next);
  noisy.thrust = first.thrust - 500.0;
  trim.update(noisy);
  const double det1 = trim.jacobian().determinant();
  std::printf("[ info ] det J: %.4g -> %.4g, damping %.3f\n", det0, det1, trim.last_damping());
  EXPECT_LT(trim.last_damping(), 1.0);
  EXPECT_GE(det1 / det0, 0.1 - 1e-9);

  TrimController exact({3300.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, j0, 1e-3, 6600.0);
  TrimControls c = exact.update(model(exact.controls()));
  exact.update(model(c));
  EXPECT_EQ(exact.last_damping(), 1.0);
}

// Near trim the steps are small: here -0.03 deg collective and 0.06 / -0.02 deg cyclic (steps
// limited to 0.06 deg). The thrust moves by 55 N, more than the 33 N tolerance of 3300 N; the
// moments by 25 N m, less than their 66 N m, and that is a revolution's scatter, which must not
// become their slope: their rows of J stay, the thrust row takes the secant.
TEST(TrimController, StepWithinTheScatterLeavesThoseRows) {
  const Eigen::Matrix3d j0 = main_terms(1.0);
  TrimController trim({3300.0, 0.0, 0.0}, {to_rad(3.4), to_rad(1.8), to_rad(-1.4)}, j0, 1e-2,
                      6600.0, to_rad(0.06));
  RotorResponse first{3400.0, 10.0, -30.0};
  trim.update(first);  // steps at most 0.06 deg
  const Eigen::Matrix3d before = trim.jacobian();
  RotorResponse second{3345.0, 35.0, -55.0};  // thrust still 1.4 tolerances off; moments: scatter
  trim.update(second);
  const Eigen::Matrix3d after = trim.jacobian();
  std::printf("[ info ] dT/dtheta0 %.4g -> %.4g N/rad; moment rows changed by %.3g\n", before(0, 0),
              after(0, 0), (after.bottomRows(2) - before.bottomRows(2)).norm());
  EXPECT_EQ(after.bottomRows(2), before.bottomRows(2));
  EXPECT_NE(after.row(0), before.row(0));
}

// Trimmed, the controls are held; then the rotor changes under them (the free wake replaces the
// prescribed one): here its thrust drops 200 N and its roll moment 150 N m. The trim taken up
// again steps from the held controls by J^-1 (target - response), and keeps the Jacobian it was
// met with through every update after. It then trims the changed rotor.
TEST(TrimController, TakenUpAgainAfterTheRotorChangedUnderHeldControls) {
  const Eigen::Matrix3d j0 = main_terms(1.0);
  TrimController trim({3300.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, j0, 1e-2, 6600.0);
  TrimControls c = trim.controls();
  for (int k = 0; k < 15 && !trim.converged(); ++k) c = trim.update(model(c));
  ASSERT_TRUE(trim.converged());
  const TrimControls held = trim.controls();
  const Eigen::Matrix3d j_held = trim.jacobian();
  const auto changed = [](const TrimControls& u) {
    RotorResponse r = model(u);
    r.thrust -= 200.0;
    r.roll_moment -= 150.0;
    return r;
  };
  const RotorResponse off = changed(held);
  c = trim.update(off);
  EXPECT_FALSE(trim.converged());
  EXPECT_EQ(trim.jacobian(), j_held);
  const Eigen::Vector3d expected =
      held.vec() + j_held.fullPivLu().solve(Eigen::Vector3d(3300.0, 0.0, 0.0) - off.vec());
  EXPECT_NEAR((c.vec() - expected).norm(), 0.0, 1e-12);
  for (int k = 0; k < 15 && !trim.converged(); ++k) c = trim.update(changed(c));
  ASSERT_TRUE(trim.converged());
  EXPECT_LT(trim.scaled_residual(changed(trim.controls())), 1.0);
  EXPECT_EQ(trim.jacobian(), j_held);
}

// Taken up again under a free wake that answers the controls 1.6 times as strongly as the wake
// the trim was met in (the first free-wake update of HART II at 4 deg steps moved the thrust
// some 1.2 to 1.8 times as far as its Jacobian said, once the held run's drift over that
// revolution is taken out: a rough estimate), and whose revolution means lag: each is that of
// 0.6 of the new controls and 0.4 of the last. From the held controls the rotor reads 300 N
// light and 150 N m off in roll. Over eight revolutions, each checked and updated when off, the
// full Newton step swings through the target and back and is off it in the last revolutions;
// half of it crosses the target by about a tolerance and stays on it.
TEST(TrimController, RelaxedRetrimFollowsAStifferLaggingWake) {
  struct Outcome {
    double worst_overshoot = 0.0;  // N, thrust error of the sign opposite to the first
    double late_residual = 0.0;    // the largest of the last three revolutions
  };
  const auto retrim = [](double relaxation) {
    TrimController trim({3300.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, main_terms(1.0), 1e-2, 6600.0,
                        TrimController::kDefaultMaxStep, {relaxation, false, std::nullopt});
    TrimControls c = trim.controls();
    for (int k = 0; k < 15 && !trim.converged(); ++k) c = trim.update(model(c));
    EXPECT_TRUE(trim.converged());
    const Eigen::Matrix3d j_met = trim.jacobian();
    const Eigen::Vector3d met = c.vec(), f_met = model(c).vec();
    const Eigen::Vector3d offset(-300.0, -150.0, 0.0);
    Eigen::Vector3d last = met;
    Outcome out;
    for (int rev = 0; rev < 8; ++rev) {
      const Eigen::Vector3d flown = 0.6 * c.vec() + 0.4 * last;
      const Eigen::Vector3d f =
          f_met + offset + 1.6 * (model(TrimControls::from(flown)).vec() - f_met);
      const RotorResponse r{f[0], f[1], f[2]};
      out.worst_overshoot = std::max(out.worst_overshoot, r.thrust - 3300.0);
      if (rev >= 5) out.late_residual = std::max(out.late_residual, trim.scaled_residual(r));
      last = c.vec();
      c = trim.update(r);
    }
    EXPECT_EQ(trim.jacobian(), j_met);
    std::printf(
        "[ info ] relaxation %.1f: worst overshoot %.0f N, last three revolutions' "
        "largest residual %.2f\n",
        relaxation, out.worst_overshoot, out.late_residual);
    return out;
  };
  const Outcome full = retrim(1.0), half = retrim(0.5);
  // Measured: full 140 N and 2.12 (it swings through the target), half 34 N and 0.93.
  EXPECT_GT(full.worst_overshoot, 3.0 * 33.0);
  EXPECT_GT(full.late_residual, 1.5);
  EXPECT_LT(half.worst_overshoot, 0.5 * full.worst_overshoot);
  EXPECT_LT(half.late_residual, 1.0);
}

// Taken up again under a free wake whose roll moment answers the controls 0.3 times as strongly
// as the wake the trim was met in (over HART II's five relaxed free-wake updates at 4 deg steps
// the roll moment moved a third as far as the met Jacobian said, perf/README.md), thrust and
// pitch moment as it says, from the held controls 200 N light and -330 / -380 N m off in roll
// and pitch (HART II's settled free wake). Each response is fed after two revolutions of the
// controls, 0.84 of the way to the new ones (0.6 per revolution, as above). Four updates: on the
// met Jacobian the roll row closes by about 0.7 of its error each and stays off; with the secant
// between those responses it learns the weak row and meets the target.
TEST(TrimController, SettledSecantLearnsAWeakerRollResponse) {
  const auto retrim = [](bool secant, double relaxation) {
    TrimController trim({3300.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, main_terms(1.0), 1e-2, 6600.0,
                        TrimController::kDefaultMaxStep, {relaxation, secant, std::nullopt});
    TrimControls c = trim.controls();
    for (int k = 0; k < 15 && !trim.converged(); ++k) c = trim.update(model(c));
    EXPECT_TRUE(trim.converged());
    const Eigen::Matrix3d j_met = trim.jacobian();
    const Eigen::Vector3d f_met = model(c).vec();
    const Eigen::Vector3d offset(-200.0, -330.0, -380.0), answer(1.0, 0.3, 1.0);
    Eigen::Vector3d last = c.vec();
    const auto settled = [&](const TrimControls& now) {
      const Eigen::Vector3d flown = 0.84 * now.vec() + 0.16 * last;
      const Eigen::Vector3d f =
          f_met + offset + answer.cwiseProduct(model(TrimControls::from(flown)).vec() - f_met);
      return RotorResponse{f[0], f[1], f[2]};
    };
    for (int update = 0; update < 4; ++update) {
      const TrimControls next = trim.update(settled(c));
      last = c.vec();
      c = next;
    }
    const double residual = trim.scaled_residual(settled(c));
    std::printf("[ info ] secant %d, relaxation %.1f: residual after four updates %.2f\n",
                int(secant), relaxation, residual);
    if (!secant) {
      EXPECT_EQ(trim.jacobian(), j_met);
    }
    return residual;
  };
  const double held_jacobian = retrim(false, 1.0), half_step = retrim(false, 0.5),
               secant = retrim(true, 1.0);
  // Measured: 1.95 on the met Jacobian, 5.18 on half its step, 0.59 with the secant.
  EXPECT_GT(held_jacobian, 1.0);
  EXPECT_GT(half_step, 1.0);
  EXPECT_LT(secant, 1.0);
}

// Taken up again on the rotor's own Jacobian columns, as perturbed runs of HART II at 4 deg steps
// measured them in the free wake (perf/README.md, "Tried: updates two revolutions apart"; the
// collective's column, not measured, is the estimate's), from its settled free wake under the
// held controls (3115 N, -308 / -378 N m). Each response is read after three revolutions of the
// controls, 0.94 of the way to them (0.6 per revolution, as above). Two updates, as ten free
// revolutions leave room for: on the met Jacobian (its cyclic columns as measured, turned 43 deg
// from the rotor's), with secants, the moments stay off; on the flap-mode estimate the trim
// started from (within 14 % of the rotor's), without, the target is met.
TEST(TrimController, RetrimOnTheEstimateMeetsTheRotorsOwnColumns) {
  const auto per_deg = [](std::initializer_list<double> rows) {
    Eigen::Matrix3d j;
    auto it = rows.begin();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) j(r, k) = *it++ / to_rad(1.0);
    return j;
  };
  const Eigen::Matrix3d rotor = per_deg({819.2, 74.0, 146.0,  //
                                         85.0, 277.0, 186.0,  //
                                         101.5, -252.0, 244.0});
  const Eigen::Matrix3d met = per_deg({819.2, -47.0, 175.0,  //
                                       85.0, 164.0, 358.0,   //
                                       101.5, -660.0, -12.0});
  const Eigen::Matrix3d estimate = per_deg({819.2, 0.0, 178.7,   //
                                            85.0, 265.3, 222.0,  //
                                            101.5, -222.0, 265.3});
  const RotorResponse target{3300.0, 0.0, 0.0};
  const Eigen::Vector3d offset(-185.0, -308.0, -378.0);
  const auto retrim = [&](RetrimPolicy policy) {
    TrimController trim(target, {}, met, 1e-2, 6600.0, TrimController::kDefaultMaxStep, policy);
    trim.update(target);  // met in the prescribed wake
    EXPECT_TRUE(trim.met_once());
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    TrimControls c = trim.controls();
    const auto settled = [&](const TrimControls& now) {
      const Eigen::Vector3d f = target.vec() + offset + rotor * (0.936 * now.vec() + 0.064 * last);
      return RotorResponse{f[0], f[1], f[2]};
    };
    for (int update = 0; update < 2; ++update) {
      const TrimControls next = trim.update(settled(c));
      last = c.vec();
      c = next;
    }
    return trim.scaled_residual(settled(c));
  };
  const double on_met = retrim({1.0, true, std::nullopt}),
               on_estimate = retrim({1.0, false, estimate});
  std::printf(
      "[ info ] residual after two updates: %.2f on the met Jacobian, %.2f on the estimate\n",
      on_met, on_estimate);
  // Measured: 5.79 on the met Jacobian, 0.19 on the estimate.
  EXPECT_GT(on_met, 1.0);
  EXPECT_LT(on_estimate, 1.0);
}

}  // namespace
}  // namespace rw::coupling
