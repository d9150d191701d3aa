#include "common/airfoil_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw {

namespace {
constexpr double two_pi = 2.0 * pi;
// Tables given in degrees from -180 to 180 span 2 pi up to rounding of the conversion.
constexpr double span_tolerance_rad = 1e-9;
}  // namespace

const char* coefficient_label(Coefficient c) {
  switch (c) {
    case Coefficient::lift:
      return "CL";
    case Coefficient::drag:
      return "CD";
    case Coefficient::moment:
      return "CM";
  }
  return "?";
}

CoefficientGrid::CoefficientGrid(std::vector<double> alpha_rad, std::vector<double> mach,
                                 std::vector<double> values)
    : m_alpha(std::move(alpha_rad)), m_mach(std::move(mach)), m_values(std::move(values)) {
  if (m_alpha.size() < 2) throw Error("CoefficientGrid: at least two angles of attack needed");
  if (m_mach.empty()) throw Error("CoefficientGrid: at least one Mach number needed");
  if (m_values.size() != m_alpha.size() * m_mach.size()) {
    throw Error("CoefficientGrid: " + std::to_string(m_values.size()) + " values for a " +
                std::to_string(m_alpha.size()) + " x " + std::to_string(m_mach.size()) + " grid");
  }
  for (std::size_t i = 1; i < m_alpha.size(); ++i) {
    if (!(m_alpha[i] > m_alpha[i - 1])) throw Error("CoefficientGrid: alpha not increasing");
  }
  for (std::size_t j = 1; j < m_mach.size(); ++j) {
    if (!(m_mach[j] > m_mach[j - 1])) throw Error("CoefficientGrid: Mach not increasing");
  }
  if (m_alpha.back() - m_alpha.front() > two_pi + span_tolerance_rad) {
    throw Error("CoefficientGrid: angles of attack span more than one period (2 pi)");
  }
  for (double v : m_values) {
    if (!std::isfinite(v)) throw Error("CoefficientGrid: non-finite coefficient");
  }
}

double CoefficientGrid::operator()(double alpha_rad, double mach) const noexcept {
  if (!std::isfinite(alpha_rad) || std::isnan(mach)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const std::size_t n_alpha = m_alpha.size();
  const std::size_t n_mach = m_mach.size();
  const double a_first = m_alpha.front();
  const double a_last = m_alpha.back();

  // Wrap into [a_first, a_first + 2 pi): fmod keeps the sign of its first argument.
  double rel = std::fmod(alpha_rad - a_first, two_pi);
  if (rel < 0.0) rel += two_pi;
  if (rel >= two_pi) rel = 0.0;  // a tiny negative rel rounded up to exactly 2 pi
  const double a = a_first + rel;

  std::size_t i0, i1;
  double t;
  if (a >= a_last) {
    // Between the last angle and the first one a period later (empty for a full-circle table
    // up to rounding, where the last row is taken).
    i0 = n_alpha - 1;
    i1 = 0;
    const double width = a_first + two_pi - a_last;
    t = width > 0.0 ? std::clamp((a - a_last) / width, 0.0, 1.0) : 0.0;
  } else {
    const auto it = std::upper_bound(m_alpha.begin(), m_alpha.end(), a);
    i1 = static_cast<std::size_t>(it - m_alpha.begin());  // 1 .. n_alpha - 1 since a < a_last
    i0 = i1 - 1;
    t = (a - m_alpha[i0]) / (m_alpha[i1] - m_alpha[i0]);
  }

  std::size_t j0, j1;
  double u;
  if (n_mach == 1 || mach <= m_mach.front()) {
    j0 = j1 = 0;
    u = 0.0;
  } else if (mach >= m_mach.back()) {
    j0 = j1 = n_mach - 1;
    u = 0.0;
  } else {
    const auto it = std::upper_bound(m_mach.begin(), m_mach.end(), mach);
    j1 = static_cast<std::size_t>(it - m_mach.begin());
    j0 = j1 - 1;
    u = (mach - m_mach[j0]) / (m_mach[j1] - m_mach[j0]);
  }

  const double* row0 = m_values.data() + i0 * n_mach;
  const double* row1 = m_values.data() + i1 * n_mach;
  const double v0 = row0[j0] + u * (row0[j1] - row0[j0]);
  const double v1 = row1[j0] + u * (row1[j1] - row1[j0]);
  return v0 + t * (v1 - v0);
}

AirfoilTable::AirfoilTable(std::string name, CoefficientGrid cl, CoefficientGrid cd,
                           CoefficientGrid cm)
    : m_name(std::move(name)), m_grids{std::move(cl), std::move(cd), std::move(cm)} {}

}  // namespace rw
