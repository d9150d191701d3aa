#pragma once
// Linear interpolation in a table, clamped at its ends: span distributions (chord, twist, section
// properties) are given at stations and held constant beyond the first and last.
#include <algorithm>
#include <vector>

namespace rw {

// xs ascending; ys one value per x. Empty tables give 0.
inline double interp_clamped(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
  if (xs.empty() || ys.empty()) return 0.0;
  if (x <= xs.front()) return ys.front();
  if (x >= xs.back()) return ys.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
  const double w = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  return (1.0 - w) * ys[k - 1] + w * ys[k];
}

}  // namespace rw
