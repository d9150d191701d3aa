#include "periodicity_monitor.hpp"

#include <cmath>

#include "common/error.hpp"

namespace rw::coupling {

PeriodicityMonitor::PeriodicityMonitor(double tolerance, int confirmations)
    : m_tolerance(tolerance), m_confirmations(confirmations) {}

std::optional<double> PeriodicityMonitor::add_revolution(const std::vector<double>& s) {
  if (m_previous.empty()) {
    m_previous = s;
    return std::nullopt;
  }
  if (s.size() != m_previous.size())
    throw Error("periodicity: revolution signatures differ in length");
  double diff2 = 0.0, norm2 = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    diff2 += (s[i] - m_previous[i]) * (s[i] - m_previous[i]);
    norm2 += s[i] * s[i];
  }
  const double change = norm2 > 0.0 ? std::sqrt(diff2 / norm2) : std::sqrt(diff2);
  m_changes.push_back(change);
  m_streak = change < m_tolerance ? m_streak + 1 : 0;
  m_previous = s;
  return change;
}

}  // namespace rw::coupling
