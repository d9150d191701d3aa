#pragma once
// Relative RMS difference of two results held as arrays of float fields (member `f`), over the
// fields [first, last) and all their entries: sqrt(sum (a - b)^2 / sum b^2).
#include <cmath>
#include <cstddef>

namespace rw::test {

template <class Fields>
double relative_rms(const Fields& a, const Fields& b, int first, int last) {
  double d = 0.0, s = 0.0;
  for (int k = first; k < last; ++k)
    for (std::size_t i = 0; i < a.f[k].size(); ++i) {
      const double e = double(a.f[k][i]) - double(b.f[k][i]);
      d += e * e;
      s += double(b.f[k][i]) * double(b.f[k][i]);
    }
  return std::sqrt(d / s);
}

}  // namespace rw::test
