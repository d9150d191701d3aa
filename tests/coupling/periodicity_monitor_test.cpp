#include "cpu/coupling/periodicity_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rw::coupling {
namespace {

// A periodic response plus a transient decaying by a factor 0.5 per revolution: the relative
// change between revolutions is then about 0.5^k * (1 - 0.5) * A / P, so periodicity at 1e-3
// must be declared exactly when that falls below the tolerance twice in a row.
TEST(PeriodicityMonitor, DeclaresPeriodicOnceTheTransientHasDecayed) {
  PeriodicityMonitor monitor(1e-3, 2);
  const int samples = 72;
  int declared_at = -1;
  for (int rev = 0; rev < 30 && declared_at < 0; ++rev) {
    std::vector<double> s(samples);
    for (int i = 0; i < samples; ++i) {
      const double psi = 2.0 * M_PI * i / samples;
      s[i] = 0.09 + 0.02 * std::sin(psi) + 0.05 * std::pow(0.5, rev) * std::cos(3 * psi);
    }
    monitor.add_revolution(s);
    if (monitor.periodic()) declared_at = rev;
  }
  // Expected change at revolution k (RMS-normalised) from the closed form above.
  const double p_rms = std::sqrt(0.09 * 0.09 + 0.02 * 0.02 / 2);
  int expected = -1, streak = 0;
  for (int k = 1; k < 30 && expected < 0; ++k) {
    const double change = 0.05 * std::pow(0.5, k) / std::sqrt(2.0) / p_rms;
    streak = change < 1e-3 ? streak + 1 : 0;
    if (streak >= 2) expected = k;
  }
  EXPECT_EQ(declared_at, expected);
  EXPECT_GT(declared_at, 2);
}

TEST(PeriodicityMonitor, ExactlyPeriodicSignalHasZeroChange) {
  PeriodicityMonitor monitor(1e-6, 1);
  const std::vector<double> s{1.0, 2.0, 3.0};
  EXPECT_FALSE(monitor.add_revolution(s).has_value());
  EXPECT_DOUBLE_EQ(*monitor.add_revolution(s), 0.0);
  EXPECT_TRUE(monitor.periodic());
}

}  // namespace
}  // namespace rw::coupling
