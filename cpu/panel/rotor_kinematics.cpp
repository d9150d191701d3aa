#include "cpu/panel/rotor_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace rw::panel {

RotorKinematics::RotorKinematics(const Case& c, double initial_azimuth_rad)
    : m_sense(c.rotor.clockwise ? -1 : 1),
      m_omega(c.operating.omega),
      m_psi0(initial_azimuth_rad),
      m_blades(c.rotor.blades > 0 ? c.rotor.blades : 1),
      m_pitch(c.operating.pitch) {
  if (c.schedule.pitch_ramp_revolutions > 0.0 && m_omega > 0.0)
    m_ramp_s = c.schedule.pitch_ramp_revolutions * 2.0 * pi / m_omega;
  const double a = c.operating.shaft_angle, u = c.operating.free_stream;
  m_free_stream = Vec3{u * std::cos(a), 0.0, u * std::sin(a)};
}

double RotorKinematics::azimuth(int blade, double t) const {
  return m_psi0 + m_omega * t + 2.0 * pi * blade / m_blades;
}

double RotorKinematics::ramp(double t, double* rate) const {
  *rate = 0.0;
  if (!(m_ramp_s > 0.0) || t >= m_ramp_s) return 1.0;
  const double tau = std::max(t, 0.0) / m_ramp_s;
  *rate = 6.0 * tau * (1.0 - tau) / m_ramp_s;
  return tau * tau * (3.0 - 2.0 * tau);
}

double RotorKinematics::pitch(double psi, double t) const {
  double rate;
  return ramp(t, &rate) * unramped_pitch(psi);
}

double RotorKinematics::unramped_pitch(double psi) const {
  double th =
      m_pitch.collective + m_pitch.cyclic_cos * std::cos(psi) + m_pitch.cyclic_sin * std::sin(psi);
  for (const PitchHarmonic& h : m_pitch.higher_harmonics)
    th += h.cosine * std::cos(h.order * psi) + h.sine * std::sin(h.order * psi);
  return th;
}

double RotorKinematics::pitch_rate(double psi, double t) const {
  // d(s theta)/dt = s'(t) theta + s d(theta)/d(psi) Omega.
  double rate;
  const double s = ramp(t, &rate);
  double d = -m_pitch.cyclic_cos * std::sin(psi) + m_pitch.cyclic_sin * std::cos(psi);
  for (const PitchHarmonic& h : m_pitch.higher_harmonics)
    d += h.order * (-h.cosine * std::sin(h.order * psi) + h.sine * std::cos(h.order * psi));
  return rate * unramped_pitch(psi) + s * d * m_omega;
}

Vec3 RotorKinematics::to_hub(const Vec3& b, double psi) const {
  const double a = m_sense * psi, c = std::cos(a), s = std::sin(a);
  return Vec3{c * b.x - s * b.y, s * b.x + c * b.y, b.z};
}

}  // namespace rw::panel
