#include "cpu/beam/blade_structure.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::beam {

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& what) {
  throw rw::InputError(where + ": key '" + key + "': " + what);
}

// Linear interpolation of station data (clamped to the end values).
template <class T>
T interp(const std::vector<double>& r, const std::vector<T>& v, double x) {
  if (x <= r.front()) return v.front();
  if (x >= r.back()) return v.back();
  const std::size_t k = std::upper_bound(r.begin(), r.end(), x) - r.begin();
  const double w = (x - r[k - 1]) / (r[k] - r[k - 1]);
  return v[k - 1] * (1.0 - w) + v[k] * w;
}

SectionProperties blend(const SectionProperties& a, const SectionProperties& b, double w) {
  auto l = [w](double x, double y) { return x * (1.0 - w) + y * w; };
  SectionProperties s;
  s.EA = l(a.EA, b.EA);
  s.GA2 = l(a.GA2, b.GA2);
  s.GA3 = l(a.GA3, b.GA3);
  s.GJ = l(a.GJ, b.GJ);
  s.EI2 = l(a.EI2, b.EI2);
  s.EI3 = l(a.EI3, b.EI3);
  s.tension_y = l(a.tension_y, b.tension_y);
  s.tension_z = l(a.tension_z, b.tension_z);
  s.mass = l(a.mass, b.mass);
  s.I11 = l(a.I11, b.I11);
  s.I22 = l(a.I22, b.I22);
  s.I33 = l(a.I33, b.I33);
  s.cg_y = l(a.cg_y, b.cg_y);
  s.cg_z = l(a.cg_z, b.cg_z);
  return s;
}

SectionProperties section_at(const BeamModel& m, double x) {
  const auto& r = m.r;
  if (x <= r.front()) return m.sections.front();
  if (x >= r.back()) return m.sections.back();
  const std::size_t k = std::upper_bound(r.begin(), r.end(), x) - r.begin();
  return blend(m.sections[k - 1], m.sections[k], (x - r[k - 1]) / (r[k] - r[k - 1]));
}

double twist_of(const BeamModel& m, double x) {
  return m.twist.empty() ? 0.0 : interp(m.r, m.twist, x);
}

BeamMesh blade_mesh(const BeamModel& m) {
  validate(m);
  const double r0 = m.r.front(), len = m.r.back() - r0, cb = std::cos(m.precone),
               sb = std::sin(m.precone);
  CurveDescription c;
  c.position = [=](double s) { return V3<double>{(r0 + s) * cb, 0.0, (r0 + s) * sb}; };
  c.frame = [&m, r0](double s) {
    return mul_dd(rotation_y(-m.precone), rotation_x(twist_of(m, r0 + s)));
  };
  c.section = [&m, r0](double s) { return section_at(m, r0 + s); };
  return build_mesh(c, uniform_arc(len, m.n_elements));
}

}  // namespace

void validate(const BeamModel& m) {
  const std::string& w = m.name;
  if (m.r.size() < 2) bad(w, "r", "expected at least 2 stations");
  for (std::size_t k = 0; k < m.r.size(); ++k) {
    if (!std::isfinite(m.r[k])) bad(w, "r", "station " + std::to_string(k) + " is not finite");
    if (k == 0 && m.r[k] < 0.0) bad(w, "r", "expected the clamp radius r[0] >= 0 m");
    if (k > 0 && !(m.r[k] > m.r[k - 1])) {
      std::ostringstream os;
      os << "expected strictly increasing stations, got r[" << k << "] = " << m.r[k]
         << " m after r[" << k - 1 << "] = " << m.r[k - 1] << " m";
      bad(w, "r", os.str());
    }
  }
  if (m.sections.size() != m.r.size())
    bad(w, "sections",
        "expected one section per station (" + std::to_string(m.r.size()) + "), got " +
            std::to_string(m.sections.size()));
  for (std::size_t k = 0; k < m.sections.size(); ++k)
    validate(m.sections[k], w + ": sections[" + std::to_string(k) + "]");
  if (!m.twist.empty() && m.twist.size() != m.r.size())
    bad(w, "twist", "expected no entries or one per station (" + std::to_string(m.r.size()) + ")");
  if (m.n_elements < 1) bad(w, "n_elements", "expected at least 1 element");
  if (!std::isfinite(m.precone) || std::abs(m.precone) >= 0.5 * pi)
    bad(w, "precone", "expected a finite angle below 90 deg in magnitude");
  if (!std::isfinite(m.pitch)) bad(w, "pitch", "expected a finite angle");
  if (!std::isfinite(m.omega)) bad(w, "omega", "expected a finite rotor speed in rad/s");
}

BladeStructure::BladeStructure(const BeamModel& model)
    : m_model(model), m_system(blade_mesh(model)) {
  const double r0 = model.r.front();
  for (double s : m_system.mesh().node_arc) m_r.push_back(r0 + s);
  m_span = {std::cos(model.precone), 0.0, std::sin(model.precone)};
  m_system.clamp(0);
  set_pitch(model.pitch);
  set_rotation_speed(model.omega);
  set_gravity(model.gravity);
}

void BladeStructure::set_rotation_speed(double omega) {
  m_model.omega = omega;
  m_system.set_frame_rotation({0.0, 0.0, omega});
}

void BladeStructure::set_pitch(double theta) {
  m_model.pitch = theta;
  const V3<double> c = wm::from_axis_angle(m_span, theta);
  for (int k = 0; k < 3; ++k) m_system.set_prescribed(0, 3 + k, c[k]);
}

void BladeStructure::set_gravity(const V3<double>& g) {
  m_model.gravity = g;
  m_system.set_gravity(g);
}

void BladeStructure::set_section_loads(const std::vector<double>& r,
                                       const std::vector<V3<double>>& force,
                                       const std::vector<V3<double>>& moment,
                                       const std::vector<V3<double>>& offset) {
  const std::string where = "section loads";
  if (r.size() < 2) bad(where, "r", "expected at least 2 stations");
  if (force.size() != r.size() || moment.size() != r.size() || offset.size() != r.size())
    bad(where, "force/moment/offset", "expected one entry per station");
  for (std::size_t k = 1; k < r.size(); ++k)
    if (!(r[k] > r[k - 1])) bad(where, "r", "expected strictly increasing stations");
  // Exact mean over [ra, rb] of the piecewise-linear distribution (zero outside r): trapezoids
  // between the element ends and the stations inside.
  auto mean = [&](const std::vector<V3<double>>& v, double ra, double rb) {
    std::vector<double> pts{ra, rb};
    for (double x : r)
      if (x > ra && x < rb) pts.push_back(x);
    std::sort(pts.begin(), pts.end());
    V3<double> acc{};
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      const double p = pts[k], q = pts[k + 1];
      const double mid = 0.5 * (p + q);
      if (mid < r.front() || mid > r.back()) continue;
      for (int c = 0; c < 3; ++c) {
        std::vector<double> comp(v.size());
        for (std::size_t s = 0; s < v.size(); ++s) comp[s] = v[s][c];
        acc[c] += 0.5 * (q - p) * (interp(r, comp, p) + interp(r, comp, q));
      }
    }
    return scale(acc, 1.0 / (rb - ra));
  };
  for (int i = 0; i < m_system.mesh().n_elements(); ++i) {
    DistributedLoad& l = m_system.element_load(i);
    l.force_dead = mean(force, m_r[i], m_r[i + 1]);
    l.moment_dead = mean(moment, m_r[i], m_r[i + 1]);
    // Offset at the element midpoint (clamped to the given stations).
    const double mid = 0.5 * (m_r[i] + m_r[i + 1]);
    for (int c = 0; c < 3; ++c) {
      std::vector<double> comp(offset.size());
      for (std::size_t s = 0; s < offset.size(); ++s) comp[s] = offset[s][c];
      l.offset[c] = interp(r, comp, mid);
    }
  }
}

void BladeStructure::set_element_loads(const std::vector<DistributedLoad>& per_element) {
  const int n = m_system.mesh().n_elements();
  if (static_cast<int>(per_element.size()) != n)
    bad("element loads", "per_element",
        "expected one load per element (" + std::to_string(n) + "), got " +
            std::to_string(per_element.size()));
  for (int i = 0; i < n; ++i) m_system.element_load(i) = per_element[i];
}

NewtonReport BladeStructure::steady(int load_steps) {
  const NewtonReport rep = m_system.solve_steady(load_steps);
  m_system.start_dynamics();
  return rep;
}

NewtonReport BladeStructure::advance(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw rw::InputError("BladeStructure::advance: expected a positive finite time step");
  return m_system.step(dt);
}

BladeStructure::Located BladeStructure::locate(double r) const {
  if (r > m_r.back() * (1.0 + 1e-12)) {
    std::ostringstream os;
    os << m_model.name << ": span station r = " << r << " m is outboard of the tip (" << m_r.back()
       << " m)";
    throw rw::InputError(os.str());
  }
  if (r <= m_r.front()) return {0, 0.0};
  const int ne = static_cast<int>(m_r.size()) - 1;
  const int k = std::min<int>(ne, std::upper_bound(m_r.begin(), m_r.end(), r) - m_r.begin());
  return {k - 1, std::min(1.0, (r - m_r[k - 1]) / (m_r[k] - m_r[k - 1]))};
}

double BladeStructure::twist_at(double r) const { return twist_of(m_model, r); }

M3<double> BladeStructure::undeformed_frame(double r) const {
  return mul_dd(rotation_y(-m_model.precone), rotation_x(twist_at(std::max(r, m_r.front()))));
}

V3<double> BladeStructure::deflection(double r) const {
  const Located l = locate(r);
  return add(scale(m_system.displacement(l.element), 1.0 - l.weight),
             scale(m_system.displacement(l.element + 1), l.weight));
}

V3<double> BladeStructure::position(double r) const { return add(scale(m_span, r), deflection(r)); }

V3<double> BladeStructure::velocity(double r) const {
  const Located l = locate(r);
  return add(scale(m_system.velocity(l.element), 1.0 - l.weight),
             scale(m_system.velocity(l.element + 1), l.weight));
}

void BladeStructure::interpolate_rotation(double r, V3<double>& c, V3<double>& c_dot) const {
  const Located l = locate(r);
  const V3<double> ca = m_system.rotation_parameters(l.element);
  V3<double> cb = m_system.rotation_parameters(l.element + 1);
  const V3<double> da = m_system.rotation_rate(l.element);
  V3<double> db = m_system.rotation_rate(l.element + 1);
  if (dot(cb, cb) > 1.0) {  // bring node b onto node a's chart (differs only past phi = pi)
    const V3<double> other = wm::other_chart(cb);
    const V3<double> d1 = sub(cb, ca), d2 = sub(other, ca);
    if (dot(d2, d2) < dot(d1, d1)) {
      const double cc = dot(cb, cb), g = 2.0 * dot(cb, db) / cc;
      db = scale(sub(db, scale(cb, g)), -16.0 / cc);
      cb = other;
    }
  }
  c = add(scale(ca, 1.0 - l.weight), scale(cb, l.weight));
  c_dot = add(scale(da, 1.0 - l.weight), scale(db, l.weight));
}

V3<double> BladeStructure::rotation_parameters(double r) const {
  V3<double> c, cd;
  interpolate_rotation(r, c, cd);
  return c;
}

M3<double> BladeStructure::rotation(double r) const {
  return mul(wm::rotation_matrix(rotation_parameters(r)), undeformed_frame(r));
}

V3<double> BladeStructure::angular_velocity(double r) const {
  V3<double> c, cd;
  interpolate_rotation(r, c, cd);
  return mul<double>(wm::tangent_spatial(c), cd);  // axial(R_dot R^T), a components
}

}  // namespace rw::beam
