#pragma once
// Detects a periodic solution revolution by revolution: the signature of a revolution (blade
// loads and deflections sampled at fixed azimuths) is compared with the previous one. The change
// ||s_k - s_{k-1}|| / ||s_k|| (RMS norms) below a tolerance for `confirmations` revolutions in a row
// means periodic.
#include <optional>
#include <vector>

namespace rw::coupling {

class PeriodicityMonitor {
 public:
  PeriodicityMonitor(double tolerance, int confirmations = 2);

  // Returns the relative change against the previous revolution (none for the first).
  std::optional<double> add_revolution(const std::vector<double>& signature);
  bool periodic() const { return m_streak >= m_confirmations; }
  const std::vector<double>& changes() const { return m_changes; }

 private:
  double m_tolerance;
  int m_confirmations;
  int m_streak = 0;
  std::vector<double> m_previous;
  std::vector<double> m_changes;
};

}  // namespace rw::coupling
