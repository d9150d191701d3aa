#include "cpu/panel/camber_line.hpp"

#include <Eigen/Dense>
#include <cctype>
#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::panel {
namespace {

bool all_digits(const std::string& s) {
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return !s.empty();
}

// Abbott & von Doenhoff, Theory of Wing Sections, p. 115 (design lift coefficient 0.3): position
// of max camber p, constant m and k1 for normal mean lines, and m, k1, k2/k1 for reflexed ones.
struct FiveDigitRow {
  double p, m, k1, m_reflex, k1_reflex, k2_over_k1;
};
constexpr FiveDigitRow kFiveDigit[] = {
    {0.05, 0.0580, 361.4, 0.0, 0.0, 0.0},
    {0.10, 0.1260, 51.64, 0.1300, 51.99, 0.000764},
    {0.15, 0.2025, 15.957, 0.2170, 15.793, 0.00677},
    {0.20, 0.2900, 6.643, 0.3180, 6.520, 0.0303},
    {0.25, 0.3910, 3.230, 0.4410, 3.191, 0.1355},
};

}  // namespace

CamberLine::CamberLine(const std::string& designation) : m_designation(designation) {
  parse(designation);
  m_zero_lift_angle = integrate_zero_lift_angle();
  m_quarter_chord_moment = integrate_quarter_chord_moment();
}

void CamberLine::parse(const std::string& designation) {
  if (!all_digits(designation) || (designation.size() != 4 && designation.size() != 5))
    throw InputError("camber line '" + designation +
                     "': expected a NACA 4-digit (e.g. 2412) or 5-digit (e.g. 23012) designation");
  if (designation.size() == 4) {
    m_family = Family::four_digit;
    m_m = (designation[0] - '0') / 100.0;
    m_p = (designation[1] - '0') / 10.0;
    if (m_m > 0.0 && (m_p <= 0.0 || m_p >= 1.0))
      throw InputError("camber line '" + designation + "': position of max camber must be 1..9");
    return;
  }
  const int l = designation[0] - '0';
  const int p = designation[1] - '0';
  const int s = designation[2] - '0';
  if (p < 1 || p > 5 || s > 1 || l < 1)
    throw InputError(
        "camber line '" + designation +
        "': 5-digit mean lines need digits 2-3 in 10..51 (normal 10-50, reflexed 21-51)");
  const FiveDigitRow& row = kFiveDigit[p - 1];
  const double cl_scale = (0.15 * l) / 0.3;  // design cl = 3 L / 20; table constants are for 0.3
  if (s == 0) {
    m_family = Family::five_digit;
    m_m = row.m;
    m_k1 = row.k1 * cl_scale;
  } else {
    if (row.k1_reflex == 0.0)
      throw InputError("camber line '" + designation + "': no reflexed mean line at p = 0.05");
    m_family = Family::five_digit_reflexed;
    m_m = row.m_reflex;
    m_k1 = row.k1_reflex * cl_scale;
    m_k2_over_k1 = row.k2_over_k1;
  }
}

double CamberLine::z(double x) const {
  switch (m_family) {
    case Family::four_digit: {
      if (m_m == 0.0) return 0.0;
      if (x < m_p) return m_m / (m_p * m_p) * (2.0 * m_p * x - x * x);
      const double q = 1.0 - m_p;
      return m_m / (q * q) * ((1.0 - 2.0 * m_p) + 2.0 * m_p * x - x * x);
    }
    case Family::five_digit: {
      const double m = m_m;
      if (x < m) return m_k1 / 6.0 * (x * x * x - 3.0 * m * x * x + m * m * (3.0 - m) * x);
      return m_k1 * m * m * m / 6.0 * (1.0 - x);
    }
    case Family::five_digit_reflexed: {
      const double m = m_m, r = m_k2_over_k1, m3 = m * m * m, q3 = std::pow(1.0 - m, 3);
      const double d3 = std::pow(x - m, 3);
      if (x < m) return m_k1 / 6.0 * (d3 - r * q3 * x - m3 * x + m3);
      return m_k1 / 6.0 * (r * d3 - r * q3 * x - m3 * x + m3);
    }
  }
  return 0.0;
}

double CamberLine::slope(double x) const {
  switch (m_family) {
    case Family::four_digit: {
      if (m_m == 0.0) return 0.0;
      if (x < m_p) return 2.0 * m_m / (m_p * m_p) * (m_p - x);
      const double q = 1.0 - m_p;
      return 2.0 * m_m / (q * q) * (m_p - x);
    }
    case Family::five_digit: {
      const double m = m_m;
      if (x < m) return m_k1 / 6.0 * (3.0 * x * x - 6.0 * m * x + m * m * (3.0 - m));
      return -m_k1 * m * m * m / 6.0;
    }
    case Family::five_digit_reflexed: {
      const double m = m_m, r = m_k2_over_k1, m3 = m * m * m, q3 = std::pow(1.0 - m, 3);
      const double d2 = 3.0 * (x - m) * (x - m);
      if (x < m) return m_k1 / 6.0 * (d2 - r * q3 - m3);
      return m_k1 / 6.0 * (r * d2 - r * q3 - m3);
    }
  }
  return 0.0;
}

double CamberLine::integrate_zero_lift_angle() const {
  // Midpoint rule in theta: the integrand is smooth in theta except for a slope kink at the
  // position of max camber (4-digit) or at m (5-digit); 4000 intervals give ~1e-7 rad.
  constexpr int n = 4000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double th = (k + 0.5) * pi / n;
    sum += slope(0.5 * (1.0 - std::cos(th))) * (std::cos(th) - 1.0);
  }
  return -sum * (pi / n) / pi;
}

double CamberLine::integrate_quarter_chord_moment() const {
  // Same rule as the zero-lift angle.
  constexpr int n = 4000;
  double a1 = 0.0, a2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double th = (k + 0.5) * pi / n;
    const double dz = slope(0.5 * (1.0 - std::cos(th)));
    a1 += dz * std::cos(th);
    a2 += dz * std::cos(2.0 * th);
  }
  const double scale = (2.0 / pi) * (pi / n);
  return 0.25 * pi * (a2 - a1) * scale;
}

double CamberLine::lattice_quarter_chord_moment(const std::vector<double>& xc) const {
  // Unit chord and speed along +x, z up; circulations counter-clockwise positive.
  const int n = static_cast<int>(xc.size()) - 1;
  std::vector<double> vx(n), vz(n), cx(n), cz(n), nx(n), nz(n);
  for (int i = 0; i < n; ++i) {
    const double x0 = xc[i], z0 = z(x0), dx = xc[i + 1] - x0, dz = z(xc[i + 1]) - z0;
    const double len = std::hypot(dx, dz);
    vx[i] = x0 + 0.25 * dx, vz[i] = z0 + 0.25 * dz;
    cx[i] = x0 + 0.75 * dx, cz[i] = z0 + 0.75 * dz;
    nx[i] = -dz / len, nz[i] = dx / len;
  }
  Eigen::MatrixXd a(n, n);
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      const double rx = cx[i] - vx[k], rz = cz[i] - vz[k];
      const double r2 = rx * rx + rz * rz;
      a(i, k) = (-rz * nx[i] + rx * nz[i]) / (2.0 * pi * r2);
    }
    rhs(i) = -nx[i];
  }
  const Eigen::VectorXd gamma = a.partialPivLu().solve(rhs);
  // Kutta-Joukowski force rho V x Gamma (lift -rho V Gamma along z), taken along the panel normal
  // as the lattice's loads are; nose-up moment about the quarter chord, rho = 1.
  double m = 0.0;
  for (int k = 0; k < n; ++k) {
    const double fn = -gamma(k) * nz[k];
    m += (vz[k] * nx[k] - (vx[k] - 0.25) * nz[k]) * fn;
  }
  return 2.0 * m;
}

}  // namespace rw::panel
