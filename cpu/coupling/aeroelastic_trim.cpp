#include "cpu/coupling/aeroelastic_trim.hpp"

#include <cmath>
#include <numeric>

#include "common/units.hpp"

namespace rw::coupling {

Eigen::Matrix3d estimated_trim_jacobian(const Case& c) {
  const double R = c.rotor.radius, r0 = c.rotor.root_cutout, rho = c.operating.density;
  const double omega = c.operating.omega, a = 2.0 * pi;
  const int nb = c.rotor.blades;
  const auto& ch = c.rotor.stations.chord;
  const double chord = ch.empty() ? 0.0 : std::accumulate(ch.begin(), ch.end(), 0.0) / ch.size();
  const double sigma = nb * chord * (R - r0) / (pi * R * R);
  const double mu = c.operating.free_stream * std::cos(c.operating.shaft_angle) / (omega * R);
  const double s = c.rotor.clockwise ? -1.0 : 1.0;
  const double moment = nb * rho * a * chord * omega * omega * (std::pow(R, 4) - std::pow(r0, 4)) / 16.0;
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  j(0, 0) = rho * pi * R * R * std::pow(omega * R, 2) * sigma * a / 6.0 * (1.0 + 1.5 * mu * mu);
  j(1, 2) = s * moment;
  j(2, 1) = -moment;
  return j;
}

}  // namespace rw::coupling
