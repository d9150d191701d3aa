#include "cpu/panel/spacing.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::panel {

std::vector<double> node_distribution(Spacing spacing, int n) {
  if (n < 1) throw InputError("panel count must be at least 1, got " + std::to_string(n));
  std::vector<double> s(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    switch (spacing) {
      case Spacing::uniform:
        s[k] = t;
        break;
      case Spacing::cosine:
      case Spacing::root_and_tip:
        s[k] = 0.5 * (1.0 - std::cos(pi * t));
        break;
      case Spacing::tip:
        s[k] = std::sin(0.5 * pi * t);
        break;
    }
  }
  s.front() = 0.0;
  s.back() = 1.0;
  return s;
}

}  // namespace rw::panel
