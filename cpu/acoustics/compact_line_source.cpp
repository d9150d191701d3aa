#include "cpu/acoustics/compact_line_source.hpp"

#include <algorithm>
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

SectionLoad section_load(const CompactLineRotor& rotor, std::size_t station, double psi_rad) {
  const CompactLineStation& st = rotor.stations[station];
  if (rotor.loads_by_azimuth.empty())
    return SectionLoad{st.f_axial_n_m, st.f_radial_n_m, st.f_tangential_n_m};
  const int m_count = static_cast<int>(rotor.loads_by_azimuth.size());
  double u = psi_rad / (2.0 * pi);
  u = (u - std::floor(u)) * m_count;  // in [0, M)
  const int m = std::min(static_cast<int>(std::floor(u)), m_count - 1);
  const double x = u - m;
  // Lagrange weights of the uniform nodes m-1, m, m+1, m+2 at m + x.
  const double w[4] = {-x * (x - 1.0) * (x - 2.0) / 6.0, (x + 1.0) * (x - 1.0) * (x - 2.0) / 2.0,
                       -(x + 1.0) * x * (x - 2.0) / 2.0, (x + 1.0) * x * (x - 1.0) / 6.0};
  SectionLoad out;
  for (int q = 0; q < 4; ++q) {
    const SectionLoad& l =
        rotor.loads_by_azimuth[((m - 1 + q) % m_count + m_count) % m_count][station];
    out.f_axial_n_m += w[q] * l.f_axial_n_m;
    out.f_radial_n_m += w[q] * l.f_radial_n_m;
    out.f_tangential_n_m += w[q] * l.f_tangential_n_m;
  }
  return out;
}

EmissionSet compact_line_emission(const CompactLineRotor& rotor, const HubMotion& motion,
                                  const SourceTimeAxis& axis, bool include_thickness,
                                  bool include_loading) {
  if (rotor.blade_count < 1) throw Error("compact_line_emission: blade_count must be >= 1");
  if (!rotor.loads_by_azimuth.empty()) {
    if (rotor.loads_by_azimuth.size() < 4)
      throw Error("compact_line_emission: an azimuth-resolved table needs at least 4 azimuths");
    for (const auto& row : rotor.loads_by_azimuth)
      if (row.size() != rotor.stations.size())
        throw Error("compact_line_emission: every azimuth needs one load per station");
  }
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
    for (std::size_t is = 0; is < rotor.stations.size(); ++is) {
      const CompactLineStation& st = rotor.stations[is];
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
        const SectionLoad ld = section_load(rotor, is, psi);
        force[k] = st.span_m * (ld.f_axial_n_m * Vec3{0.0, 0.0, 1.0} + ld.f_radial_n_m * er +
                                (sgn * ld.f_tangential_n_m) * et);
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

namespace {

constexpr const char* kSteadyHeader =
    "radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m";
constexpr const char* kAzimuthHeader =
    "psi_deg,radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m";

struct Row {
  int line;
  std::vector<double> v;
};

// Numeric rows of a compact-line file; azimuth = true when the header starts with psi_deg.
std::vector<Row> parse_compact_file(const std::string& path, bool& azimuth) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the compact-line file");
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  std::size_t columns = 0;
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    if (!header_seen) {
      std::string compact;
      for (char ch : line)
        if (ch != ' ') compact += ch;
      if (compact == kSteadyHeader) {
        azimuth = false;
        columns = 6;
      } else if (compact == kAzimuthHeader) {
        azimuth = true;
        columns = 7;
      } else {
        throw InputError(at + "expected the header '" + kSteadyHeader + "' or '" + kAzimuthHeader +
                         "', found '" + line + "'");
      }
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    Row row{line_no, {}};
    while (std::getline(ss, cell, ',')) {
      if (row.v.size() >= columns)
        throw InputError(at + "expected " + std::to_string(columns) + " columns, found more");
      try {
        std::size_t used = 0;
        const double x = std::stod(cell, &used);
        while (used < cell.size() && cell[used] == ' ') ++used;
        if (used != cell.size()) throw std::invalid_argument(cell);
        row.v.push_back(x);
      } catch (const std::exception&) {
        throw InputError(at + "column " + std::to_string(row.v.size() + 1) +
                         ": expected a number, found '" + cell + "'");
      }
    }
    if (row.v.size() != columns)
      throw InputError(at + "expected " + std::to_string(columns) + " columns, found " +
                       std::to_string(row.v.size()));
    const std::size_t o = azimuth ? 1 : 0;
    if (!(row.v[o] > 0.0) || !(row.v[o + 1] > 0.0) || !(row.v[o + 2] >= 0.0))
      throw InputError(at + "expected radius_m > 0, span_m > 0 and area_m2 >= 0");
    rows.push_back(row);
  }
  if (!header_seen || rows.empty())
    throw InputError(path + ": expected the header '" + std::string(kSteadyHeader) + "' (or '" +
                     kAzimuthHeader + "') and at least one station");
  return rows;
}

}  // namespace

std::vector<CompactLineStation> read_compact_line_csv(const std::string& path) {
  const CompactLineRotor r = read_compact_line_file(path);
  if (!r.loads_by_azimuth.empty())
    throw InputError(path + ": expected steady loads (header '" + std::string(kSteadyHeader) +
                     "'), found an azimuth-resolved table");
  return r.stations;
}

CompactLineRotor read_compact_line_file(const std::string& path) {
  bool azimuth = false;
  const std::vector<Row> rows = parse_compact_file(path, azimuth);
  CompactLineRotor rotor;
  if (!azimuth) {
    for (const Row& r : rows)
      rotor.stations.push_back(CompactLineStation{r.v[0], r.v[1], r.v[2], r.v[3], r.v[4], r.v[5]});
    return rotor;
  }
  // Blocks of equal psi: the first block defines the stations.
  std::size_t n_st = 0;
  while (n_st < rows.size() && rows[n_st].v[0] == rows[0].v[0]) ++n_st;
  if (rows.size() % n_st != 0)
    throw InputError(path + ": expected blocks of " + std::to_string(n_st) +
                     " stations per azimuth, found " + std::to_string(rows.size()) + " rows");
  const std::size_t n_psi = rows.size() / n_st;
  if (n_psi < 4) throw InputError(path + ": expected at least 4 azimuths");
  const double dpsi = 360.0 / n_psi;
  for (std::size_t m = 0; m < n_psi; ++m) {
    std::vector<SectionLoad> loads;
    for (std::size_t i = 0; i < n_st; ++i) {
      const Row& r = rows[m * n_st + i];
      const std::string at = path + ":" + std::to_string(r.line) + ": ";
      if (std::abs(r.v[0] - m * dpsi) > 1e-6 * 360.0)
        throw InputError(at + "psi_deg: expected " + std::to_string(m * dpsi) +
                         " (uniform azimuths from 0 below 360 deg, " + std::to_string(n_st) +
                         " stations each), found " + std::to_string(r.v[0]));
      if (m == 0) {
        rotor.stations.push_back(CompactLineStation{r.v[1], r.v[2], r.v[3], 0.0, 0.0, 0.0});
      } else if (r.v[1] != rows[i].v[1] || r.v[2] != rows[i].v[2] || r.v[3] != rows[i].v[3]) {
        throw InputError(at +
                         "expected the stations of the first azimuth block in the same "
                         "order (radius_m, span_m, area_m2)");
      }
      loads.push_back(SectionLoad{r.v[4], r.v[5], r.v[6]});
    }
    rotor.loads_by_azimuth.push_back(loads);
  }
  return rotor;
}

}  // namespace rw::acoustics
