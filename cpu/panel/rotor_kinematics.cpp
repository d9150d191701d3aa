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

namespace {

// 3 tau^2 - 2 tau^3 over [start, start + duration], 0 before and 1 after; rate in 1/s.
double smooth_step(double t, double start, double duration, double* rate) {
  *rate = 0.0;
  if (!(duration > 0.0) || t >= start + duration) return 1.0;
  const double tau = std::max(t - start, 0.0) / duration;
  *rate = 6.0 * tau * (1.0 - tau) / duration;
  return tau * tau * (3.0 - 2.0 * tau);
}

double theta(const PitchControl& p, double psi) {
  double th = p.collective + p.cyclic_cos * std::cos(psi) + p.cyclic_sin * std::sin(psi);
  for (const PitchHarmonic& h : p.higher_harmonics)
    th += h.cosine * std::cos(h.order * psi) + h.sine * std::sin(h.order * psi);
  return th;
}

double dtheta_dpsi(const PitchControl& p, double psi) {
  double d = -p.cyclic_cos * std::sin(psi) + p.cyclic_sin * std::cos(psi);
  for (const PitchHarmonic& h : p.higher_harmonics)
    d += h.order * (-h.cosine * std::sin(h.order * psi) + h.sine * std::cos(h.order * psi));
  return d;
}

}  // namespace

double RotorKinematics::ramp(double t, double* rate) const {
  return smooth_step(t, 0.0, m_ramp_s, rate);
}

double RotorKinematics::move_weight(double t, double* rate) const {
  return smooth_step(t, m_move.start, m_move.duration, rate);
}

void RotorKinematics::move_controls(const PitchControl& to, double t, double duration_s) {
  // The controls in force at t start the new move; a move under way ends there.
  double rate;
  const double w = move_weight(t, &rate);
  PitchControl now = m_pitch;
  if (w < 1.0) {
    const PitchControl& a = m_move.from;
    now.collective = a.collective + w * (m_pitch.collective - a.collective);
    now.cyclic_cos = a.cyclic_cos + w * (m_pitch.cyclic_cos - a.cyclic_cos);
    now.cyclic_sin = a.cyclic_sin + w * (m_pitch.cyclic_sin - a.cyclic_sin);
  }
  m_move = ControlMove{now, t, duration_s};
  m_pitch = to;
}

double RotorKinematics::pitch(double psi, double t) const {
  double rate;
  const double s = ramp(t, &rate), w = move_weight(t, &rate);
  const double b = theta(m_pitch, psi);
  if (w >= 1.0) return s * b;
  // a + w (b - a): a move to the controls in force changes no bit.
  const double a = theta(m_move.from, psi);
  return s * (a + w * (b - a));
}

double RotorKinematics::pitch_rate(double psi, double t) const {
  // d(s theta)/dt = s'(t) theta + s (dtheta/dt at fixed psi + dtheta/dpsi Omega), theta blending
  // the move's two controls by its weight w(t).
  double ds, dw;
  const double s = ramp(t, &ds), w = move_weight(t, &dw);
  const double b = theta(m_pitch, psi), db = dtheta_dpsi(m_pitch, psi);
  if (w >= 1.0) return ds * b + s * db * m_omega;
  // Summed as the settled case is, the move's own rate last: a move to the controls in force
  // changes no bit here either.
  const double a = theta(m_move.from, psi), da = dtheta_dpsi(m_move.from, psi);
  const double th = a + w * (b - a), dth = da + w * (db - da);
  return ds * th + s * dth * m_omega + s * dw * (b - a);
}

Vec3 RotorKinematics::to_hub(const Vec3& b, double psi) const {
  const double a = m_sense * psi, c = std::cos(a), s = std::sin(a);
  return Vec3{c * b.x - s * b.y, s * b.x + c * b.y, b.z};
}

}  // namespace rw::panel
