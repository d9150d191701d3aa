#include "cpu/acoustics/compact_line_source.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/acoustics/source_time_derivative.hpp"

namespace rw::acoustics {

SourceTimeAxis SourceTimeAxis::one_revolution(double omega_rad_s, int n_steps) {
  if (omega_rad_s == 0.0 || n_steps < 4)
    throw Error("SourceTimeAxis::one_revolution: need omega != 0 and at least 4 steps");
  return SourceTimeAxis{0.0, 2.0 * pi / std::abs(omega_rad_s) / n_steps, n_steps, true};
}

SourceTimeAxis SourceTimeAxis::span(double tau_begin_s, double tau_end_s, double dtau_max_s) {
  if (!(tau_end_s > tau_begin_s) || !(dtau_max_s > 0.0))
    throw Error("SourceTimeAxis::span: need tau_end > tau_begin and dtau > 0");
  const int intervals = static_cast<int>(std::ceil((tau_end_s - tau_begin_s) / dtau_max_s));
  return SourceTimeAxis{tau_begin_s, (tau_end_s - tau_begin_s) / intervals, intervals + 1, false};
}

EmissionSet compact_line_emission(const CompactLineRotor& rotor, const HubMotion& motion,
                                  const SourceTimeAxis& axis, bool include_thickness,
                                  bool include_loading) {
  if (rotor.blade_count < 1) throw Error("compact_line_emission: blade_count must be >= 1");
  const int n = axis.n_steps;
  EmissionSet es;
  es.tau0_s = axis.tau0_s;
  es.dtau_s = axis.dtau_s;
  es.n_steps = n;
  es.periodic = axis.periodic;
  const double om = rotor.omega_rad_s;
  const double sgn = om >= 0.0 ? 1.0 : -1.0;
  const Vec3 V = motion.hub_velocity_m_s;
  std::vector<Vec3> force(n);
  for (int b = 0; b < rotor.blade_count; ++b) {
    for (const CompactLineStation& st : rotor.stations) {
      const std::size_t base_t = es.compact_thickness.size();
      if (include_thickness) es.compact_thickness.resize(base_t + n);
      const std::size_t base_l = es.loading.size();
      if (include_loading) es.loading.resize(base_l + n);
      for (int k = 0; k < n; ++k) {
        const double tau = axis.tau0_s + k * axis.dtau_s;
        const double psi = rotor.psi0_rad + 2.0 * pi * b / rotor.blade_count + om * tau;
        const Vec3 er{std::cos(psi), std::sin(psi), 0.0};
        const Vec3 et{-std::sin(psi), std::cos(psi), 0.0};
        // Rigid rotation about +z: rho = r e_r, v = omega r e_t, a = -omega^2 rho,
        // j = -omega^3 r e_t; plus the hub's uniform velocity V.
        const Vec3 y = tau * V + st.radius_m * er;
        const Vec3 v = V + (om * st.radius_m) * et;
        const Vec3 a = (-om * om * st.radius_m) * er;
        const Vec3 j = (-om * om * om * st.radius_m) * et;
        if (include_thickness)
          es.compact_thickness[base_t + k] =
              CompactThicknessSample{y, v, a, j, st.area_m2 * st.span_m};
        force[k] = st.span_m * (st.f_axial_n_m * Vec3{0.0, 0.0, 1.0} + st.f_radial_n_m * er +
                                (sgn * st.f_tangential_n_m) * et);
        if (include_loading) es.loading[base_l + k] = LoadingSample{y, v, a, force[k], Vec3{}};
      }
      if (include_loading) {
        const std::vector<Vec3> fdot = source_time_derivative(force, axis.dtau_s, axis.periodic);
        for (int k = 0; k < n; ++k) es.loading[base_l + k].force_dot_n_s = fdot[k];
      }
    }
  }
  return es;
}

std::vector<double> midpoint_spans(const std::vector<double>& radii_m, double r_hub_m,
                                   double r_tip_m) {
  const std::size_t n = radii_m.size();
  std::vector<double> spans(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = i == 0 ? r_hub_m : 0.5 * (radii_m[i - 1] + radii_m[i]);
    const double hi = i + 1 == n ? r_tip_m : 0.5 * (radii_m[i] + radii_m[i + 1]);
    spans[i] = hi - lo;
  }
  return spans;
}

std::vector<CompactLineStation> read_compact_line_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the compact-line file");
  static const char* kHeader =
      "radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m";
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  std::vector<CompactLineStation> out;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      std::string compact;
      for (char ch : line)
        if (ch != ' ') compact += ch;
      if (compact != kHeader)
        throw InputError(path + ":" + std::to_string(line_no) + ": expected the header '" +
                         kHeader + "', found '" + line + "'");
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    double v[6];
    int col = 0;
    while (std::getline(ss, cell, ',')) {
      if (col >= 6)
        throw InputError(path + ":" + std::to_string(line_no) + ": expected 6 columns, found more");
      try {
        std::size_t used = 0;
        v[col] = std::stod(cell, &used);
        while (used < cell.size() && cell[used] == ' ') ++used;
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        throw InputError(path + ":" + std::to_string(line_no) + ": column " +
                         std::to_string(col + 1) + ": expected a number, found '" + cell + "'");
      }
      ++col;
    }
    if (col != 6)
      throw InputError(path + ":" + std::to_string(line_no) + ": expected 6 columns, found " +
                       std::to_string(col));
    if (!(v[0] > 0.0) || !(v[1] > 0.0) || !(v[2] >= 0.0))
      throw InputError(path + ":" + std::to_string(line_no) +
                       ": expected radius_m > 0, span_m > 0 and area_m2 >= 0");
    out.push_back(CompactLineStation{v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  if (!header_seen || out.empty())
    throw InputError(path + ": expected the header '" + std::string(kHeader) +
                     "' and at least one station");
  return out;
}

}  // namespace rw::acoustics
