// Observer-time interpolation: convergence of the source-time-dominant signal with the number of
// source steps, against the observer-time-dominant evaluation (retarded time solved per observer
// time by Newton, exact kinematics), for a rotating compact volume at M = 0.8 seen from 1.5 a in
// the rotor plane (strong Doppler compression of the reception times). The only error left is
// the interpolation of the unevenly spaced reception times onto the observer grid (relative L2
// error over 3001 observer times, which averages out where the nodes happen to fall): cubic
// Lagrange must converge at order 4, linear at order 2 (observed order between successive
// halvings of dtau within 0.25 of the nominal one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/f1a_kernels.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/acoustics/source_time_derivative.hpp"

namespace rw::acoustics {
namespace {

constexpr double kA = 1.0, kC = 340.0, kRho = 1.2, kV = 1e-3;

double exact_pressure(double omega, const Vec3& x, double t) {
  // Newton on F(tau) = t - tau - |x - y(tau)| / c; F' = -(1 - M_r) < 0.
  double tau = t - norm(x) / kC;
  for (int it = 0; it < 50; ++it) {
    const Vec3 y{kA * std::cos(omega * tau), kA * std::sin(omega * tau), 0.0};
    const Vec3 v{-omega * kA * std::sin(omega * tau), omega * kA * std::cos(omega * tau), 0.0};
    const Vec3 rv = x - y;
    const double f = t - tau - norm(rv) / kC;
    const double mr = dot(v, rv) / (norm(rv) * kC);
    tau += f / (1.0 - mr);
    if (std::abs(f) < 1e-16) break;
  }
  const double ph = omega * tau;
  const Vec3 er{std::cos(ph), std::sin(ph), 0.0}, et{-std::sin(ph), std::cos(ph), 0.0};
  const Vec3 y = kA * er, v = (omega * kA) * et, a = (-omega * omega * kA) * er;
  const Vec3 j = (-omega * omega * omega * kA) * et;
  return compact_thickness_pa(x - y, v, a, j, kV, kRho, kC);
}

double max_error(Interpolation how, int n_steps) {
  const double omega = 0.8 * kC / kA;
  CompactLineRotor rotor;
  rotor.blade_count = 1;
  rotor.omega_rad_s = omega;
  rotor.stations.push_back(CompactLineStation{kA, 1.0, kV, 0.0, 0.0, 0.0});
  const HubMotion still = flight_frame(Vec3{}, true);
  const EmissionSet es = compact_line_emission(
      rotor, still, SourceTimeAxis::one_revolution(omega, n_steps), true, false);
  ObserverTimeGrid grid;
  grid.n_samples = 3001;  // many points, unrelated to the source steps: a smooth norm
  grid.interpolation = how;
  const Vec3 x{1.5 * kA, 0.0, 0.0};
  const NoiseResult res = evaluate_noise(es, point_observers({x}), Medium{kRho, kC}, still, grid);
  double err2 = 0.0, ref2 = 0.0;
  for (std::size_t i = 0; i < res.signals[0].t_s.size(); ++i) {
    const double ref = exact_pressure(omega, x, res.signals[0].t_s[i]);
    err2 += std::pow(res.signals[0].thickness_pa[i] - ref, 2);
    ref2 += ref * ref;
  }
  return std::sqrt(err2 / ref2);
}

void check_order(Interpolation how, double nominal, const char* name) {
  double prev = max_error(how, 512);
  for (int n : {1024, 2048, 4096}) {
    const double e = max_error(how, n);
    const double order = std::log2(prev / e);
    std::printf("%s interpolation: %d steps/rev, relative L2 error %.3e, observed order %.2f\n",
                name, n, e, order);
    EXPECT_NEAR(order, nominal, 0.25) << name << " at " << n << " steps";
    prev = e;
  }
}

TEST(ObserverTimeInterpolation, CubicConvergesAtFourthOrder) {
  check_order(Interpolation::cubic, 4.0, "cubic");
}

TEST(ObserverTimeInterpolation, LinearConvergesAtSecondOrder) {
  check_order(Interpolation::linear, 2.0, "linear");
}

// The loading-rate scheme: second-order central differences, second-order one-sided ends.
TEST(SourceTimeDerivative, CentralAndOneSidedDifferencesAreSecondOrder) {
  auto err = [](int n, bool periodic) {
    const double T = 1.0, dt = periodic ? T / n : T / (n - 1);
    std::vector<double> f(n);
    for (int k = 0; k < n; ++k) f[k] = std::sin(2.0 * pi * k * dt / T + 0.3);
    const std::vector<double> d = source_time_derivative(f, dt, periodic);
    double e = 0.0;
    for (int k = 0; k < n; ++k)
      e = std::max(e, std::abs(d[k] - 2.0 * pi / T * std::cos(2.0 * pi * k * dt / T + 0.3)));
    return e;
  };
  for (bool periodic : {true, false}) {
    const double order = std::log2(err(64, periodic) / err(128, periodic));
    EXPECT_NEAR(order, 2.0, 0.15) << (periodic ? "periodic" : "aperiodic");
  }
}

}  // namespace
}  // namespace rw::acoustics

namespace rw::acoustics {
namespace {

// A tip moving supersonically towards an in-plane observer (M_r reaches 1): Formulation 1A is
// singular there and the evaluator must refuse rather than return garbage.
TEST(ObserverTimeInterpolation, SupersonicApproachIsRefused) {
  CompactLineRotor rotor;
  rotor.blade_count = 1;
  rotor.omega_rad_s = 1.1 * kC / kA;
  rotor.stations.push_back(CompactLineStation{kA, 0.1, kV, 0.0, 0.0, 0.0});
  const HubMotion still = flight_frame(Vec3{}, true);
  const EmissionSet es = compact_line_emission(
      rotor, still, SourceTimeAxis::one_revolution(rotor.omega_rad_s, 360), true, false);
  EXPECT_THROW(evaluate_noise(es, point_observers({Vec3{3.0, 0.0, 0.0}}), Medium{kRho, kC}, still,
                              ObserverTimeGrid{}),
               Error);
}

}  // namespace
}  // namespace rw::acoustics
