#pragma once
// Source-time derivatives of sampled quantities (loading rate, normal-velocity rate, offsets).
// Scheme: second-order central differences f'(k) = (f(k+1) - f(k-1)) / (2 dtau); periodic
// histories wrap around; at the ends of an aperiodic history the second-order one-sided formula
// f'(0) = (-3 f0 + 4 f1 - f2) / (2 dtau) (and its mirror) keeps the order. Truncation error
// -dtau^2 f'''/6 inside; tests check the observed order.
#include <vector>

#include "common/error.hpp"

namespace rw::acoustics {

// values: one element's series of n samples, stride 1. T: double or Vec3.
template <class T>
std::vector<T> source_time_derivative(const std::vector<T>& values, double dtau_s, bool periodic) {
  const int n = static_cast<int>(values.size());
  if (n < 3) throw Error("source_time_derivative: at least 3 source samples are needed");
  std::vector<T> out(values.size());
  const double h2 = 1.0 / (2.0 * dtau_s);
  for (int k = 1; k + 1 < n; ++k) out[k] = (values[k + 1] - values[k - 1]) * h2;
  if (periodic) {
    out[0] = (values[1] - values[n - 1]) * h2;
    out[n - 1] = (values[0] - values[n - 2]) * h2;
  } else {
    out[0] = (values[0] * -3.0 + values[1] * 4.0 - values[2]) * h2;
    out[n - 1] = (values[n - 1] * 3.0 - values[n - 2] * 4.0 + values[n - 3]) * h2;
  }
  return out;
}

}  // namespace rw::acoustics
