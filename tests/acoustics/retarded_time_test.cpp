// Exact emission delay for a uniformly moving observer and the wind-tunnel closed form.
#include "cpu/acoustics/retarded_time.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cpu/acoustics/medium.hpp"

namespace rw::acoustics {
namespace {

// Wind-tunnel frame (hub and microphones fixed, flow U along +x): in the medium frame the
// observer moves with -U, and d at emission equals the tunnel separation r. The general root
// must equal the Garrick-triangle closed form of DESIGN.md. Both are closed forms in double
// precision: agreement to 1e-12 relative (a few ulp of cancellation in the quadratic).
TEST(RetardedTime, MovingObserverRootEqualsWindTunnelClosedForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  const double c = 340.0;
  for (double mach : {0.0, 0.1, 0.3, 0.6, 0.9}) {
    const double U = mach * c;
    const HubMotion tunnel = wind_tunnel_frame(Vec3{U, 0.0, 0.0});
    for (int i = 0; i < 200; ++i) {
      const Vec3 r{u(rng), u(rng), u(rng)};
      const double s = emission_delay_s(r, observer_velocity(tunnel), c);
      const double s_ref = wind_tunnel_delay_s(r, U, c);
      EXPECT_NEAR(s, s_ref, 1e-12 * s_ref) << "M " << mach;
    }
  }
}

// The delay satisfies the defining propagation condition |x(tau + s) - y| = c s in the medium
// frame, for observers moving in any direction (flight frame with carried microphones);
// checked against an independent bisection root to 1e-12 relative.
TEST(RetardedTime, DelaySatisfiesPropagationConditionAndMatchesBisection) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double c = 340.0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 d = 30.0 * Vec3{u(rng), u(rng), u(rng)};
    Vec3 v{u(rng), u(rng), u(rng)};
    v = (0.85 * c * std::abs(u(rng)) / norm(v)) * v;
    const double s = emission_delay_s(d, v, c);
    EXPECT_NEAR(norm(d + s * v), c * s, 1e-12 * c * s);
    // f(s) = |d + v s| - c s decreases monotonically for |v| < c: bisection on [0, big].
    double lo = 0.0, hi = 10.0;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (norm(d + mid * v) - c * mid > 0.0 ? lo : hi) = mid;
    }
    EXPECT_NEAR(s, 0.5 * (lo + hi), 1e-12 * s);
  }
}

}  // namespace
}  // namespace rw::acoustics
