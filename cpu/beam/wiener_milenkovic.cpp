#include "cpu/beam/wiener_milenkovic.hpp"

#include <algorithm>
#include <cmath>

namespace rw::beam::wm {

V3<double> from_matrix(const M3<double>& r) {
  // Shepperd (1978): take the largest of 4 q_k^2 to avoid cancellation, then the rest.
  const double tr = r[0][0] + r[1][1] + r[2][2];
  const double cand[4] = {tr, r[0][0], r[1][1], r[2][2]};
  const int k = static_cast<int>(std::max_element(cand, cand + 4) - cand);
  double q0, q1, q2, q3;
  if (k == 0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q0 = 0.25 * s;
    q1 = (r[2][1] - r[1][2]) / s;
    q2 = (r[0][2] - r[2][0]) / s;
    q3 = (r[1][0] - r[0][1]) / s;
  } else if (k == 1) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r[0][0] - tr);
    q1 = 0.25 * s;
    q0 = (r[2][1] - r[1][2]) / s;
    q2 = (r[0][1] + r[1][0]) / s;
    q3 = (r[0][2] + r[2][0]) / s;
  } else if (k == 2) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r[1][1] - tr);
    q2 = 0.25 * s;
    q0 = (r[0][2] - r[2][0]) / s;
    q1 = (r[0][1] + r[1][0]) / s;
    q3 = (r[1][2] + r[2][1]) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * r[2][2] - tr);
    q3 = 0.25 * s;
    q0 = (r[1][0] - r[0][1]) / s;
    q1 = (r[0][2] + r[2][0]) / s;
    q2 = (r[1][2] + r[2][1]) / s;
  }
  if (q0 < 0.0) {  // q and -q are the same rotation; q0 >= 0 gives phi <= pi, |c| <= 4
    q0 = -q0;
    q1 = -q1;
    q2 = -q2;
    q3 = -q3;
  }
  const double f = 4.0 / (1.0 + q0);  // c = 4 q / (1 + q0)
  return {f * q1, f * q2, f * q3};
}

}  // namespace rw::beam::wm
