// The smallest core a particle step can integrate (common/particle_stability.hpp): its two premises
// checked on a straight filament of particles, the release floor's formula checked against them;
// and the relaxation of strengths towards their field's vorticity on the same filament.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "common/particle_stability.hpp"
#include "cpu/particles/vorticity_relaxation.hpp"
#include "tests/particles/engine_fixture.hpp"

namespace rw::particles::test {
namespace {

class CoreStability : public EngineTest {};

constexpr double kGamma = 1.0;  // m^2/s
constexpr double kSigma = 0.1;  // m
constexpr double kSpacing = 0.5 * kSigma;
constexpr int kParticles = 400;  // 20 m of filament along z, centred on the origin

// Straight filament along z; the strengths tilted by `tilt` (radians) about y, alternately to +x
// and -x. A uniform tilt would not turn: the transposed scheme conserves the sum of the strengths,
// and along a uniform filament every particle would keep its own.
ParticleArrays filament(double tilt) {
  ParticleArrays a;
  const double s = kGamma * kSpacing;
  for (int k = 0; k < kParticles; ++k) {
    const double z = (k - 0.5 * (kParticles - 1)) * kSpacing;
    const double t = k % 2 ? tilt : -tilt;
    a.push_back({0.0, 0.0, z}, {s * std::sin(t), 0.0, s * std::cos(t)}, kSigma);
  }
  return a;
}

// Largest strength component across the axis over the middle fifth of the filament, where the
// open ends (10 m away) do not reach.
double max_across(const ParticleArrays& a) {
  double m = 0.0;
  for (std::size_t k = 2 * kParticles / 5; k < 3 * kParticles / 5; ++k)
    m = std::max(m, std::hypot(double(a.alpha_x[k]), double(a.alpha_y[k])));
  return m;
}

// The filament turns the fluid near its axis at Omega = c_k Gamma / (2 sigma^2), c_k the line
// integral of the kernel's smoothing function, worked out by hand: Winckelmans-Leonard
// 15/(8 pi) * int (1 + s^2)^(-7/2) ds = 15/(8 pi) * 16/15 = 2/pi; Gaussian
// (2 pi)^(-3/2) * int exp(-s^2/2) ds = 1/(2 pi). The engine's velocity u(d) = Omega d at
// d = sigma / 100 must match to 0.5 % (the spacing of sigma / 2 sums the smooth kernel to far
// better; FP32 velocities ~1e-6 relative), and the constant the release floor uses must be these.
TEST_P(CoreStability, FilamentTurnsItsAxisAtTheStatedRate) {
  const struct {
    Kernel kernel;
    double c_k;
  } cases[] = {{Kernel::winckelmans_leonard, 2.0 / 3.141592653589793},
               {Kernel::gaussian, 1.0 / (2.0 * 3.141592653589793)}};
  for (const auto& [k, c_k] : cases) {
    EXPECT_NEAR(filament_centre_vorticity(k), c_k, 1e-15);
    ParticleOptions o;
    o.kernel = k;
    auto e = make(o);
    e->append(filament(0.0).view());
    const double d = 0.01 * kSigma;
    std::vector<Vec3> pts{{d, 0.0, 0.0}}, u(1);
    e->induced_velocity(pts, u);
    const double omega = c_k * kGamma / (2.0 * kSigma * kSigma);
    EXPECT_NEAR(u[0].y / d, omega, 5e-3 * omega) << "kernel " << static_cast<int>(k);
    EXPECT_NEAR(u[0].x, 0.0, 1e-3 * omega * d);
  }
}

// A strength tilted off the axis turns at Omega; below the scheme's reach along the imaginary axis
// (Omega dt = 0.8 y_max) 30 steps leave the tilt within 30 % of its start (linear theory: Heun
// x1.13, RK3 x0.17, observed 1.11 and 0.18), above it (Omega dt = 2 y_max) the tilt grows more
// than tenfold (Heun: x61 in theory, 40 observed; RK3 6x per step). So the floor that keeps
// Omega dt <= y_max (stable_core) marks where the step turns unstable; it is not a tuned value.
TEST_P(CoreStability, TiltStaysBoundedBelowTheReachAndGrowsAboveIt) {
  for (Integrator in : {Integrator::heun, Integrator::rk3_williamson}) {
    ParticleOptions o;
    o.integrator = in;
    o.max_alpha_growth_per_step = std::numeric_limits<double>::infinity();  // growth is the point
    const double omega = filament_centre_vorticity(o.kernel) * kGamma / (2.0 * kSigma * kSigma);
    for (double fraction : {0.8, 2.0}) {
      auto e = make(o);
      const ParticleArrays start = filament(1e-3);
      e->append(start.view());
      const double dt = fraction * imaginary_axis_reach(in) / omega;
      double growth = 0.0;  // largest over the steps; the unstable runs stop once past 10
      for (int s = 0; s < 30 && growth <= 10.0; ++s) {
        e->step(dt, s * dt, {});
        ParticleArrays now;
        e->download(now);
        growth = std::max(growth, max_across(now) / max_across(start));
      }
      if (fraction < 1.0)
        EXPECT_LT(growth, 1.3) << "integrator " << static_cast<int>(in);
      else
        EXPECT_GT(growth, 10.0) << "integrator " << static_cast<int>(in);
    }
    // The floor is the core at which this filament's turning sits exactly at the reach.
    const double dt = 1e-3;
    const double sigma = stable_core(kGamma, dt, o.kernel, in);
    EXPECT_NEAR(filament_centre_vorticity(o.kernel) * kGamma / (2.0 * sigma * sigma) * dt,
                imaginary_axis_reach(in), 1e-12);
  }
}

// The engine's limit after a step: a strong particle of small core grows to sigma^3 = q |alpha|
// (FP32: 1e-5 relative), a weak one 10 m away keeps its core; strengths are untouched (the two
// particles induce ~1e-6 m/s on each other, so nothing turns or stretches measurably).
TEST_P(CoreStability, LimitGrowsOnlyTheCoresTheStepCannotIntegrate) {
  ParticleOptions o;
  o.limit_cores_to_step = true;
  auto e = make(o);
  ParticleArrays a;
  a.push_back({0.0, 0.0, 0.0}, {0.0, 0.0, 1e-2}, 1e-3);  // |alpha| dt / sigma^3 = 1e4 x dt
  a.push_back({10.0, 0.0, 0.0}, {0.0, 0.0, 1e-6}, 0.1);
  e->append(a.view());
  const double dt = 1e-3;
  e->step(dt, 0.0, {});
  ParticleArrays out;
  e->download(out);
  // zeta(0) = 15/(8 pi) (Winckelmans-Leonard), Heun's reach 0.53: sigma^3 = zeta(0) |alpha| dt
  // / 1.06.
  const double q = 15.0 / (8.0 * 3.141592653589793) * dt / (2.0 * 0.53);
  EXPECT_NEAR(core_limit_coefficient(dt, o.kernel, o.integrator), q, 1e-15);
  EXPECT_NEAR(out.sigma[0], std::cbrt(q * 1e-2), 1e-5 * std::cbrt(q * 1e-2));
  EXPECT_GT(out.sigma[0], 1e-3);
  EXPECT_EQ(out.sigma[1], 0.1f);
  EXPECT_NEAR(out.alpha_z[0], 1e-2, 1e-8);
  EXPECT_NEAR(out.alpha_z[1], 1e-6, 1e-12);
}

// Pedrizzetti relaxation on the alternately tilted filament. The alternating across-axis parts are
// a mode of wavelength 2 h = sigma, which the cores smooth: the field's vorticity keeps a fraction
// r < 0.15 of it (measured 0.096 for W&L). Full relaxation (f = 1) leaves that fraction, a second
// one r^2 (the mode is damped geometrically, to 10 % of r), and relaxation is linear in f: f = 0.5
// leaves (1 - f) + f r (to 1e-3; FP32). The largest turn is the tilt less the part the field
// keeps, (1 - r) tilt. No |alpha| grows; an untilted filament is left alone (its strengths are its
// vorticity, to round-off).
TEST_P(CoreStability, RelaxationTurnsStrengthsOntoTheirFieldsVorticity) {
  const double tilt = 0.2;
  const ParticleArrays a = filament(tilt);
  const auto relaxed = [&](double f, int times) {
    auto e = make();
    e->append(a.view());
    for (int k = 0; k < times; ++k) {
      const RelaxationCounts c = relax_to_vorticity(*e, f);
      EXPECT_EQ(c.relaxed, a.size());
      if (k == 0) {
        EXPECT_NEAR(c.max_turn_rad, tilt * (1.0 - 0.1), 0.06 * tilt);
      }
    }
    ParticleArrays out;
    e->download(out);
    // Full relaxation keeps |alpha|; a partial one shortens it to at least cos(tilt / 2) of it.
    for (std::size_t k = 0; k < a.size(); ++k) {
      const double m0 = norm(a.alpha(k)), m = norm(out.alpha(k));
      EXPECT_LE(m, m0 * (1.0 + 1e-6)) << k;
      EXPECT_GE(m, m0 * (f == 1.0 ? 1.0 - 1e-6 : std::cos(0.5 * tilt) - 1e-6)) << k;
    }
    return max_across(out) / max_across(a);
  };
  const double r = relaxed(1.0, 1), r2 = relaxed(1.0, 2), half = relaxed(0.5, 1);
  std::printf("[ info ] across-axis strength left: %.4g (f = 1), %.4g (twice), %.4g (f = 0.5)\n", r,
              r2, half);
  EXPECT_LT(r, 0.15);
  EXPECT_NEAR(r2, r * r, 0.1 * r * r);
  EXPECT_NEAR(half, 0.5 + 0.5 * r, 1e-3);
  auto e = make();
  e->append(filament(0.0).view());
  EXPECT_LT(relax_to_vorticity(*e, 1.0).max_turn_rad, 1e-3);
  EXPECT_THROW(relax_to_vorticity(*e, 1.5), InputError);
}

// The relaxation the engine does inside its step (set_relaxation) against a pass of its own
// after the step: the step's last stage evaluates the vorticity O(dt) before the step's end, so
// over a step of 1e-6 s (the filament turns at about 30 rad/s: 3e-5 of a radian) the two agree
// to 1e-4 of the largest strength, FP32 round-off included; the relaxation itself moves the
// tilted strengths by about f * tilt = 0.1 of it. Off while mutual induction is off.
TEST_P(CoreStability, RelaxationInsideTheStepMatchesAPassAfterIt) {
  const double dt = 1e-6, f = 0.5;
  const ParticleArrays a = filament(0.2);
  const auto stepped = [&](bool inside, bool after, bool mutual = true) {
    auto e = make();
    e->append(a.view());
    e->set_mutual_induction(mutual);
    e->set_relaxation(inside ? f : 0.0);
    e->step(dt, 0.0, {});
    if (after) relax_to_vorticity(*e, f);
    ParticleArrays out;
    e->download(out);
    return out;
  };
  const auto largest_difference = [](const ParticleArrays& x, const ParticleArrays& y) {
    double d = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) d = std::max(d, norm(x.alpha(k) - y.alpha(k)));
    return d;
  };
  const double scale = kGamma * kSpacing;
  const ParticleArrays inside = stepped(true, false), after = stepped(false, true);
  const ParticleArrays plain = stepped(false, false);
  const double gap = largest_difference(inside, after) / scale;
  const double moved = largest_difference(inside, plain) / scale;
  std::printf("[ info ] relaxed inside vs after the step: %.3g; relaxation moved %.3g\n", gap,
              moved);
  EXPECT_LT(gap, 1e-4);
  EXPECT_GT(moved, 0.05);
  EXPECT_LT(largest_difference(stepped(true, false, false), stepped(false, false, false)), 1e-12);
  auto e = make();
  EXPECT_THROW(e->set_relaxation(-0.1), InputError);
}

}  // namespace
RW_INSTANTIATE_FOR_BACKENDS(CoreStability);
}  // namespace rw::particles::test
