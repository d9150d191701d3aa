#pragma once
// 3-vectors and 3x3 matrices over any scalar (double or Dual), for the element residual. Eigen's
// fixed-size types would also work with duals, but these few inline loops keep the differentiated
// code small and easy to read next to the equations it implements.
#include <array>

namespace rw::beam {

template <class S>
using V3 = std::array<S, 3>;
// Row-major 3x3: m[i][j] is row i, column j.
template <class S>
using M3 = std::array<std::array<S, 3>, 3>;

template <class S>
V3<S> add(const V3<S>& a, const V3<S>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class S>
V3<S> sub(const V3<S>& a, const V3<S>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class S, class T>
V3<S> scale(const V3<S>& a, const T& s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
template <class S>
S dot(const V3<S>& a, const V3<S>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class S>
V3<S> cross(const V3<S>& a, const V3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
// Lift a plain vector to scalar type S.
template <class S>
V3<S> lift(const V3<double>& a) {
  return {S(a[0]), S(a[1]), S(a[2])};
}

// m * a and m^T * a for any mix of plain and dual scalars (result in the "wider" type R).
template <class R, class MS, class VS>
V3<R> mul(const M3<MS>& m, const V3<VS>& a) {
  V3<R> r;
  for (int i = 0; i < 3; ++i) r[i] = R(a[0] * m[i][0]) + R(a[1] * m[i][1]) + R(a[2] * m[i][2]);
  return r;
}
template <class R, class MS, class VS>
V3<R> mul_t(const M3<MS>& m, const V3<VS>& a) {
  V3<R> r;
  for (int i = 0; i < 3; ++i) r[i] = R(a[0] * m[0][i]) + R(a[1] * m[1][i]) + R(a[2] * m[2][i]);
  return r;
}
// a * b for a dual matrix a and a plain matrix b.
template <class S>
M3<S> mul(const M3<S>& a, const M3<double>& b) {
  M3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}
inline M3<double> transpose(const M3<double>& a) {
  M3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}
inline M3<double> mul_dd(const M3<double>& a, const M3<double>& b) { return mul<double>(a, b); }
inline M3<double> identity3() { return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

}  // namespace rw::beam
