// Rotating point monopole (compact volume) and rotating point force against closed-form
// harmonic amplitudes, near and far field, medium at rest, observer fixed.
//
// Reference (derived here, independent of Formulation 1A): a source on the circle
// y(tau) = a (cos Omega tau, sin Omega tau, 0) observed at fixed x. Its field is periodic with
// T = 2 pi / Omega; with P_n = (1/T) int_0^T p(t) exp(-i n Omega t) dt and the change of variable
// t = tau + r(tau)/c, dt = (1 - M_r) dtau:
//  - point volume V (p = rho0 V d^2/dt^2 [1/(4 pi r (1-M_r))]), integrating by parts twice:
//      P_n = -(n Omega)^2 rho0 V / (4 pi T) int_0^T exp(-i n Omega (tau + r/c)) / r dtau;
//  - point force F on the fluid (p = (1/4 pi)[ (1/c) d/dt (F.rhat / (r(1-M_r))) + F.rhat /
//    (r^2 (1-M_r)) ], Farassat's Formulation 1 for a compact dipole), integrating by parts once:
//      P_n = 1/(4 pi T) int_0^T [ i n Omega F.rhat / (c r) + F.rhat / r^2 ]
//            exp(-i n Omega (tau + r/c)) dtau.
// One integral per harmonic, exact in the near field, evaluated by the trapezoidal rule on 8192
// points (spectrally accurate for a smooth periodic integrand).
// Far field (r0 >> a, polar angle theta from the axis, z = n M sin theta, M = Omega a / c):
//   |P_n| = (n Omega)^2 rho0 V |J_n(z)| / (4 pi r0)                       (monopole),
//   |P_n| = n Omega |J_n(z)| |F_z cos theta + F_t / M| / (4 pi c r0)      (Gutin / Lowson),
// F_t the force component along the direction of motion.
//
// Tolerance 0.1 dB (issue 6). Our discretisation (2048 source steps, cubic interpolation,
// 1024 observer samples) contributes < 1e-3 dB; the far-field formulas are evaluated at
// r0 = 1000 a where their neglected terms (a / r0, 1 / (k r0)) are below 0.02 dB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "common/units.hpp"
#include "cpu/acoustics/compact_line_source.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/acoustics/spectrum.hpp"

namespace rw::acoustics {
namespace {

constexpr double kA = 1.0;        // radius of the circle (m)
constexpr double kC = 340.0;      // m/s
constexpr double kRho = 1.2;      // kg/m^3
constexpr double kVolume = 1e-3;  // m^3
constexpr double kFz = -150.0;    // N on the fluid (thrust 150 N)
constexpr double kFt = 20.0;      // N along the motion

using cd = std::complex<double>;

struct Source {
  double omega;
  bool force;
  bool varying =
      false;  // force modulated with azimuth: F(psi) = F (1 + 0.4 sin psi + 0.15 cos 3 psi)
};

double modulation(const Source& s, double psi) {
  return s.varying ? 1.0 + 0.4 * std::sin(psi) + 0.15 * std::cos(3.0 * psi) : 1.0;
}

// Exact harmonic n by one integral (trapezoidal rule).
cd reference_harmonic(const Source& s, const Vec3& x, int n) {
  const int m = 8192;
  const double T = 2.0 * pi / s.omega;
  cd sum = 0.0;
  for (int i = 0; i < m; ++i) {
    const double tau = T * i / m;
    const double ph = s.omega * tau;
    const Vec3 y{kA * std::cos(ph), kA * std::sin(ph), 0.0};
    const Vec3 rv = x - y;
    const double r = norm(rv);
    const cd e = std::exp(cd(0.0, -n * s.omega * (tau + r / kC)));
    if (!s.force) {
      sum += e / r;
    } else {
      const Vec3 F = modulation(s, ph) * Vec3{-kFt * std::sin(ph), kFt * std::cos(ph), kFz};
      const double fr = dot(F, rv) / r;
      sum += (cd(0.0, n * s.omega * fr / (kC * r)) + fr / (r * r)) * e;
    }
  }
  sum /= static_cast<double>(m);  // (1/T) int dtau
  if (!s.force) return -std::pow(n * s.omega, 2) * kRho * kVolume / (4.0 * pi) * sum;
  return sum / (4.0 * pi);
}

// Our Formulation 1A prediction: |P_n| for n = 1 .. n_max.
std::vector<double> predicted_harmonics(const Source& s, const Vec3& x, int n_max) {
  CompactLineRotor rotor;
  rotor.blade_count = 1;
  rotor.omega_rad_s = s.omega;
  // One station of span 1 m: volume = area, force = load per unit span.
  rotor.stations.push_back(CompactLineStation{kA, 1.0, s.force ? 0.0 : kVolume, s.force ? kFz : 0.0,
                                              0.0, s.force ? kFt : 0.0});
  if (s.varying) {
    // Azimuth-resolved table, 72 azimuths (5 deg): 4-point interpolation error ~ 1e-5.
    for (int m = 0; m < 72; ++m) {
      const double g = modulation(s, 2.0 * pi * m / 72.0);
      rotor.loads_by_azimuth.push_back({SectionLoad{g * kFz, 0.0, g * kFt}});
    }
  }
  const HubMotion still = flight_frame(Vec3{}, true);
  const EmissionSet es = compact_line_emission(
      rotor, still, SourceTimeAxis::one_revolution(s.omega, 2048), !s.force, s.force);
  ObserverTimeGrid grid;
  grid.n_samples = 1024;
  const NoiseResult res = evaluate_noise(es, point_observers({x}), Medium{kRho, kC}, still, grid);
  std::vector<double> p(grid.n_samples);
  for (int j = 0; j < grid.n_samples; ++j) p[j] = res.signals[0].total_pa(j);
  const auto c = fourier_coefficients(p);
  std::vector<double> out;
  for (int n = 1; n <= n_max; ++n) out.push_back(std::abs(c[n]));
  return out;
}

double db(double ratio) { return 20.0 * std::log10(ratio); }

struct PointCase {
  const char* name;
  double mach;  // rotational Mach number of the source
  bool force;
  Vec3 observer;
};

class RotatingPointSource : public testing::TestWithParam<PointCase> {};

TEST_P(RotatingPointSource, HarmonicsMatchOneIntegralPerHarmonicWithinTenthDb) {
  const PointCase st = GetParam();
  const Source s{st.mach * kC / kA, st.force};
  const int n_max = 8;
  const std::vector<double> got = predicted_harmonics(s, st.observer, n_max);
  const double p1 = std::abs(reference_harmonic(s, st.observer, 1));
  double worst = 0.0;
  for (int n = 1; n <= n_max; ++n) {
    const double ref = std::abs(reference_harmonic(s, st.observer, n));
    if (ref < 1e-4 * p1) continue;  // 80 dB down: not a meaningful level comparison
    EXPECT_LT(std::abs(db(got[n - 1] / ref)), 0.1) << st.name << " harmonic " << n;
    worst = std::max(worst, std::abs(db(got[n - 1] / ref)));
  }
  std::printf("%s: worst harmonic level difference %.2e dB\n", st.name, worst);
}

INSTANTIATE_TEST_SUITE_P(
    NearField, RotatingPointSource,
    testing::Values(PointCase{"monopole_inplane_2a", 0.6, false, Vec3{2.0, 0.0, 0.0}},
                    PointCase{"monopole_above_M08", 0.8, false, Vec3{1.2, 0.5, 1.0}},
                    PointCase{"force_inplane_2a", 0.6, true, Vec3{2.0, 0.0, 0.0}},
                    PointCase{"force_below_M08", 0.8, true, Vec3{0.9, -0.7, -1.3}}),
    [](const testing::TestParamInfo<PointCase>& i) { return std::string(i.param.name); });

// A force whose magnitude varies with azimuth (forward-flight-like loads from an azimuth-resolved
// compact-line table): the one-integral reference holds for any F(tau), so the same 0.1 dB.
TEST(RotatingPointSourceVaryingLoad, AzimuthResolvedForceMatchesOneIntegralPerHarmonic) {
  for (const Vec3& x : {Vec3{2.0, 0.0, 0.0}, Vec3{0.9, -0.7, -1.3}}) {
    Source s{0.7 * kC / kA, true, true};
    const std::vector<double> got = predicted_harmonics(s, x, 8);
    const double p1 = std::abs(reference_harmonic(s, x, 1));
    for (int n = 1; n <= 8; ++n) {
      const double ref = std::abs(reference_harmonic(s, x, n));
      if (ref < 1e-4 * p1) continue;
      EXPECT_LT(std::abs(db(got[n - 1] / ref)), 0.1) << "harmonic " << n;
    }
  }
}

// Far field: our prediction against the Bessel-function forms.
TEST(RotatingPointSourceFarField, MonopoleAndGutinForceWithinTenthDb) {
  const double r0 = 1000.0 * kA;
  double worst = 0.0;
  for (bool force : {false, true}) {
    for (double theta : {60.0 * deg, 80.0 * deg, 100.0 * deg, 135.0 * deg}) {
      const double mach = 0.7;
      const Source s{mach * kC / kA, force};
      const Vec3 x = r0 * Vec3{std::sin(theta), 0.0, std::cos(theta)};
      const std::vector<double> got = predicted_harmonics(s, x, 6);
      for (int n = 1; n <= 6; ++n) {
        const double z = n * mach * std::sin(theta);
        const double jn = std::abs(std::cyl_bessel_j(static_cast<double>(n), z));
        const double ref = force ? n * s.omega * jn * std::abs(kFz * std::cos(theta) + kFt / mach) /
                                       (4.0 * pi * kC * r0)
                                 : std::pow(n * s.omega, 2) * kRho * kVolume * jn / (4.0 * pi * r0);
        if (jn < 1e-3) continue;
        EXPECT_LT(std::abs(db(got[n - 1] / ref)), 0.1)
            << (force ? "force" : "monopole") << " theta " << theta / deg << " n " << n;
        worst = std::max(worst, std::abs(db(got[n - 1] / ref)));
      }
    }
  }
  std::printf("far field: worst harmonic level difference %.2e dB\n", worst);
}

}  // namespace
}  // namespace rw::acoustics
