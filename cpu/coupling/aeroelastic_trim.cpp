#include "cpu/coupling/aeroelastic_trim.hpp"

#include <cmath>
#include <numeric>

#include "common/interpolation.hpp"
#include "common/units.hpp"
#include "cpu/coupling/blade_mapping.hpp"

namespace rw::coupling {
namespace {

// Simpson's rule: exact for the pitch and flap arms (cubics), and to round-off for the mass
// moments (the stations' mass is piecewise linear).
template <class F>
double integral(double a, double b, F f) {
  constexpr int kIntervals = 400;  // even
  if (!(b > a)) return 0.0;
  const double h = (b - a) / kIntervals;
  double sum = f(a) + f(b);
  for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return sum * h / 3.0;
}

}  // namespace

double flap_inertia(const Case& c) {
  if (!c.rotor.structure || c.rotor.structure->mass_per_length.empty()) return 0.0;
  const SectionStructure& s = *c.rotor.structure;
  const double e = clamp_radius(c);
  return integral(e, c.rotor.radius, [&](double r) {
    return interp_clamped(s.r, s.mass_per_length, r) * (r - e) * (r - e);
  });
}

Eigen::Matrix3d estimated_trim_jacobian(const Case& c, double flap_frequency) {
  const double R = c.rotor.radius, r0 = c.rotor.root_cutout, rho = c.operating.density;
  const double omega = c.operating.omega, a = 2.0 * pi;
  const int nb = c.rotor.blades;
  const auto& ch = c.rotor.stations.chord;
  const double chord = ch.empty() ? 0.0 : std::accumulate(ch.begin(), ch.end(), 0.0) / ch.size();
  const double sigma = nb * chord * (R - r0) / (pi * R * R);
  const double mu = c.operating.free_stream * std::cos(c.operating.shaft_angle) / (omega * R);
  const double s = c.rotor.clockwise ? -1.0 : 1.0;
  const double inertia = flap_inertia(c);
  const bool flapping = flap_frequency > 0.0 && inertia > 0.0;
  // Rigid blades: the whole first-harmonic lift moment about the rotor centre reaches the hub,
  // 90 deg from the pitch.
  const double e = flapping ? clamp_radius(c) : 0.0;
  const double pitch_arm = integral(r0, R, [e](double r) { return r * r * (r - e); });
  const double moment = nb * rho * a * chord * omega * omega * pitch_arm / 4.0;
  double along = 1.0, across = 0.0;
  if (flapping) {
    const double flap_arm = integral(r0, R, [e](double r) { return r * (r - e) * (r - e); });
    const double p = std::pow(flap_frequency / omega, 2) - 1.0;     // nu^2 - 1
    const double g = rho * a * chord * flap_arm / (2.0 * inertia);  // flap damping, per rev
    const double d = p * p + g * g;
    along = p * p / d;
    across = p * g / d;
  }
  const double collective_share =
      2.0 * mu * R * integral(r0, R, [e](double r) { return r * (r - e); }) / pitch_arm;
  const double disc = rho * pi * R * R * std::pow(omega * R, 2) * sigma * a;
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 0) = disc / 6.0 * (1.0 + 1.5 * mu * mu);
  j(0, 2) = disc * mu / 4.0;
  j(1, 1) = s * moment * across;
  j(1, 2) = s * moment * along;
  j(2, 1) = -moment * along;
  j(2, 2) = moment * across;
  j(1, 0) = collective_share * j(1, 2);
  j(2, 0) = collective_share * j(2, 2);
  return j;
}

}  // namespace rw::coupling
