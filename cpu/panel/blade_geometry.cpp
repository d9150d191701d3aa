#include "cpu/panel/blade_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/interpolation.hpp"
#include "cpu/panel/spacing.hpp"

namespace rw::panel {

Vec3 rotate_about(const Vec3& e, double a, const Vec3& v) {
  // Rodrigues: v cos a + (e x v) sin a + e (e . v)(1 - cos a).
  const double c = std::cos(a), s = std::sin(a);
  return v * c + cross(e, v) * s + e * (dot(e, v) * (1.0 - c));
}

Vec3 rotate_by_vector(const Vec3& rotation, const Vec3& v) {
  const double a = norm(rotation);
  if (a < 1e-300) return v;
  return rotate_about(rotation / a, a, v);
}

BladeGeometry::BladeGeometry(const Rotor& rotor, const Discretisation& disc)
    : m_nc(disc.chordwise_panels),
      m_ns(disc.spanwise_panels),
      m_sense(rotor.clockwise ? -1 : 1),
      m_precone(rotor.precone),
      m_pitch_axis(rotor.pitch_axis) {
  const BladeStations& st = rotor.stations;
  if (st.r.size() < 2 || st.chord.size() != st.r.size() || st.twist.size() != st.r.size())
    throw InputError("blade stations: need at least two stations with r, chord and twist each");
  if (!(rotor.radius > rotor.root_cutout) || rotor.root_cutout < 0.0)
    throw InputError("rotor: radius must exceed the root cutout (>= 0)");
  m_station_r = st.r;
  for (std::size_t k = 0; k < rotor.airfoils.size(); ++k)
    m_lines.emplace_back(rotor.airfoils[k].camber_line);
  m_station_airfoil.assign(st.r.size(), 0);
  for (std::size_t s = 0; s < st.r.size(); ++s) {
    if (m_lines.empty()) break;
    if (s >= st.airfoil.size()) continue;
    bool found = false;
    for (std::size_t k = 0; k < rotor.airfoils.size(); ++k)
      if (rotor.airfoils[k].name == st.airfoil[s]) {
        m_station_airfoil[s] = static_cast<int>(k);
        found = true;
      }
    if (!found)
      throw InputError("blade station " + std::to_string(s) + ": unknown airfoil '" +
                       st.airfoil[s] + "'");
  }
  if (m_lines.empty()) m_lines.emplace_back("0012");  // flat mean line when no airfoil is given

  const std::vector<double> s = node_distribution(disc.spanwise_spacing, m_ns);
  m_xc = node_distribution(
      disc.chordwise_spacing == Spacing::uniform ? Spacing::uniform : Spacing::cosine, m_nc);
  for (const CamberLine& line : m_lines)
    m_line_moment.push_back(line.lattice_quarter_chord_moment(m_xc));
  m_r.resize(m_ns + 1);
  m_chord.resize(m_ns + 1);
  m_twist.resize(m_ns + 1);
  m_sweep.resize(m_ns + 1);
  const std::vector<double> no_sweep(st.r.size(), 0.0);
  for (int j = 0; j <= m_ns; ++j) {
    m_r[j] = rotor.root_cutout + s[j] * (rotor.radius - rotor.root_cutout);
    m_chord[j] = interp_clamped(st.r, st.chord, m_r[j]);
    m_twist[j] = interp_clamped(st.r, st.twist, m_r[j]);
    m_sweep[j] = interp_clamped(st.r, st.sweep.size() == st.r.size() ? st.sweep : no_sweep, m_r[j]);
  }
  m_camber.resize(node_count());
  for (int j = 0; j <= m_ns; ++j) {
    int a = 0, b = 0;
    double w = 0.0;
    airfoil_weights(m_r[j], a, b, w);
    for (int i = 0; i <= m_nc; ++i)
      m_camber[j * (m_nc + 1) + i] = (1.0 - w) * m_lines[a].z(m_xc[i]) + w * m_lines[b].z(m_xc[i]);
  }
}

void BladeGeometry::airfoil_weights(double r, int& a, int& b, double& w) const {
  const auto& xs = m_station_r;
  if (r <= xs.front()) {
    a = b = m_station_airfoil.front();
    w = 0.0;
    return;
  }
  if (r >= xs.back()) {
    a = b = m_station_airfoil.back();
    w = 0.0;
    return;
  }
  const auto it = std::upper_bound(xs.begin(), xs.end(), r);
  const std::size_t k = static_cast<std::size_t>(it - xs.begin());
  a = m_station_airfoil[k - 1];
  b = m_station_airfoil[k];
  w = (r - xs[k - 1]) / (xs[k] - xs[k - 1]);
}

double BladeGeometry::zero_lift_angle(double r) const {
  int a = 0, b = 0;
  double w = 0.0;
  airfoil_weights(r, a, b, w);
  return (1.0 - w) * m_lines[a].zero_lift_angle() + w * m_lines[b].zero_lift_angle();
}

double BladeGeometry::camber_moment(double r) const {
  int a = 0, b = 0;
  double w = 0.0;
  airfoil_weights(r, a, b, w);
  return (1.0 - w) * m_line_moment[a] + w * m_line_moment[b];
}

void BladeGeometry::build(double pitch_rad, double pitch_rate_rad_s,
                          std::span<const StationDeflection> deflections, std::vector<Vec3>& x,
                          std::vector<Vec3>& v) const {
  if (!deflections.empty() && static_cast<int>(deflections.size()) != m_ns + 1)
    throw Error("blade deflections: expected " + std::to_string(m_ns + 1) + " nodes, got " +
                std::to_string(deflections.size()));
  x.resize(node_count());
  v.resize(node_count());
  const double sg = m_sense;
  // Pitch axis after precone (rotation of x_B towards +z by the precone angle), the lead direction
  // (direction of rotation) and the section's up direction before pitch.
  const Vec3 e{std::cos(m_precone), 0.0, std::sin(m_precone)};
  const Vec3 lead{0.0, sg, 0.0};
  const Vec3 up{-std::sin(m_precone), 0.0, std::cos(m_precone)};
  for (int j = 0; j <= m_ns; ++j) {
    // Nose-up pitch turns the leading edge (lead side) towards +z: a rotation about +e for a
    // counter-clockwise rotor, about -e for a clockwise one.
    const double theta = pitch_rad + m_twist[j];
    const Vec3 aft = rotate_about(e, sg * theta, -lead);
    const Vec3 upp = rotate_about(e, sg * theta, up);
    const Vec3 omega_pitch = e * (sg * pitch_rate_rad_s);
    const StationDeflection d = deflections.empty() ? StationDeflection{} : deflections[j];
    const Vec3 axis_point = e * m_r[j] + d.displacement;
    for (int i = 0; i <= m_nc; ++i) {
      const int k = j * (m_nc + 1) + i;
      // Chord point x/c lies (x/c - pitch axis) chords aft of the pitch axis, shifted aft by the
      // sweep offset of the station; the mean line lifts it by z/c chords.
      const Vec3 local = aft * (m_sweep[j] + (m_xc[i] - m_pitch_axis) * m_chord[j]) +
                         upp * (m_camber[k] * m_chord[j]);
      const Vec3 arm = rotate_by_vector(d.rotation, local);
      x[k] = axis_point + arm;
      v[k] =
          d.velocity + cross(d.angular_velocity + rotate_by_vector(d.rotation, omega_pitch), arm);
    }
  }
}

}  // namespace rw::panel
