// Time domain (benchmarks sec. 5): simply supported beam released from rest in its second mode.
// BDF2 applied to a harmonic oscillator of frequency w has a relative period error of
// (w dt)^2 / 3 and a numerical damping ratio of (w dt)^3 / 4 to leading order; the test measures
// both from the computed response and checks their size and their observed orders in dt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/beam/modal_analysis.hpp"
#include "tests/beam/beam_test_helpers.hpp"

namespace rw::beam {
namespace {

constexpr int kElements = 32;  // node kElements / 4 sits at x = L / 4
constexpr double kAmplitude = 1e-3;

BeamSystem simply_supported() {
  SectionProperties s;
  s.EI2 = 1.0;
  s.EI3 = 100.0;  // in-plane bending far stiffer, so the two bending families do not mix
  s.EA = s.GA2 = s.GA3 = s.GJ = 1e6;  // other compliances 1e-6
  s.mass = 1.0;
  BeamSystem sys(straight_beam({0, 0, 0}, identity3(), 1.0, kElements, s));
  for (int k = 0; k < 3; ++k) sys.fix(0, k);  // pin
  sys.fix(0, 3);                              // no rigid twist
  sys.fix(kElements, 1);                      // roller: u2 = u3 = 0, u1 free
  sys.fix(kElements, 2);
  return sys;
}

// Initial condition: the static deflection under q = EI (2 pi / L)^4 a sin(2 pi x / L), whose
// exact solution is a sin(2 pi x / L); released from rest (all rates zero).
void second_mode_shape(BeamSystem& sys) {
  const double k = 2.0 * pi;
  for (int i = 0; i < kElements; ++i) {
    const double x = sys.mesh().elements[i].midpoint[0];
    sys.element_load(i).force_dead = {0.0, 0.0, std::pow(k, 4) * kAmplitude * std::sin(k * x)};
  }
  sys.solve_steady(1);
  sys.clear_loads();
}

struct Measured {
  double period_error, damping_ratio;
};

// Fits w_(n+1) = c1 w_n - c2 w_(n-1) (exact for a sampled damped sinusoid) by least squares over
// the samples after the first two periods; rho = |rho| e^(i phi) with |rho|^2 = c2, 2 Re rho = c1.
Measured run(int steps_per_period, double omega_h) {
  BeamSystem sys = simply_supported();
  sys.set_tolerance(1e-12);
  second_mode_shape(sys);
  const double dt = 2.0 * pi / omega_h / steps_per_period;
  sys.start_dynamics();
  std::vector<double> w;
  const int periods = 12;
  for (int n = 0; n < periods * steps_per_period; ++n) {
    sys.step(dt);
    w.push_back(sys.displacement(kElements / 4)[2]);
  }
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (std::size_t n = 2 * steps_per_period; n + 1 < w.size(); ++n) {
    a11 += w[n] * w[n];
    a12 += -w[n] * w[n - 1];
    a22 += w[n - 1] * w[n - 1];
    b1 += w[n + 1] * w[n];
    b2 += -w[n + 1] * w[n - 1];
  }
  const double det = a11 * a22 - a12 * a12;
  const double c1 = (b1 * a22 - a12 * b2) / det, c2 = (a11 * b2 - a12 * b1) / det;
  const double mag = std::sqrt(c2), phi = std::acos(0.5 * c1 / mag), delta = -std::log(mag);
  return {omega_h * dt / phi - 1.0, delta / std::hypot(delta, phi)};
}

TEST(BeamDynamic, SimplySupportedSecondModeBdf2PeriodAndDamping) {
  // Semi-discrete frequency of the mesh (modal analysis), so the time error is measured alone;
  // it must itself match the exact (2 pi / L)^2 sqrt(EI / rho A) = 39.4784 rad/s to the spatial
  // O(h^2) error (0.65 % on 32 elements, measured 2.6 % on 16; tolerance 1 %).
  BeamSystem sys = simply_supported();
  sys.solve_steady(1);
  double omega_h = 0.0;
  for (const BeamMode& m : modal_analysis(sys, 8))
    if (m.flap_share > 0.9 && m.frequency > 20.0) {
      omega_h = m.frequency;
      break;
    }
  ASSERT_NEAR(omega_h / 39.4784, 1.0, 1e-2);

  const Measured m20 = run(20, omega_h), m40 = run(40, omega_h), m80 = run(80, omega_h);
  for (const Measured& m : {m20, m40, m80})
    std::printf("BDF2 measured: period error %.4e, damping ratio %.4e\n", m.period_error,
                m.damping_ratio);
  for (auto [m, n] : {std::pair{m40, 40}, std::pair{m80, 80}}) {
    const double h = 2.0 * pi / n;
    // Leading-order predictions; the next terms are O(h^4) and O(h^5), i.e. within 5 % at
    // w dt <= 0.16 (exact BDF2 roots: 2.4 % and 5 % below the leading terms at 40 steps).
    EXPECT_NEAR(m.period_error / (h * h / 3.0), 1.0, 0.06) << n << " steps per period";
    EXPECT_NEAR(m.damping_ratio / (h * h * h / 4.0), 1.0, 0.08) << n << " steps per period";
  }
  // Observed orders between 40 and 80 steps per period: 2 for the period, 3 for the damping.
  EXPECT_NEAR(std::log2(m40.period_error / m80.period_error), 2.0, 0.1);
  EXPECT_NEAR(std::log2(m40.damping_ratio / m80.damping_ratio), 3.0, 0.15);
  EXPECT_GT(m20.period_error, m40.period_error);
}

}  // namespace
}  // namespace rw::beam
