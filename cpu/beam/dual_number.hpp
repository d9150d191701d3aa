#pragma once
// Forward-mode dual numbers with a fixed number of directions. The element residual is written once
// as a template; evaluated on Dual<N> it returns the residual and its exact Jacobian with respect
// to the N element unknowns in one pass (derivatives by the chain rule, not by differencing), which
// is what Newton's method and the modal linearisation need.
#include <array>

namespace rw::beam {

template <int N>
struct Dual {
  double v = 0.0;             // value
  std::array<double, N> d{};  // d(value)/d(input k)

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals
  // The k-th independent variable with value `value`.
  static Dual variable(double value, int k) {
    Dual x(value);
    x.d[k] = 1.0;
    return x;
  }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int k = 0; k < N; ++k) d[k] += o.d[k];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int k = 0; k < N; ++k) d[k] -= o.d[k];
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    for (int k = 0; k < N; ++k) d[k] = d[k] * o.v + v * o.d[k];
    v *= o.v;
    return *this;
  }
  Dual& operator*=(double s) {
    for (int k = 0; k < N; ++k) d[k] *= s;
    v *= s;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    const double q = v * inv;
    for (int k = 0; k < N; ++k) d[k] = (d[k] - q * o.d[k]) * inv;
    v = q;
    return *this;
  }
  Dual& operator+=(double s) {
    v += s;
    return *this;
  }
  Dual& operator-=(double s) {
    v -= s;
    return *this;
  }
};

template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
Dual<N> operator+(Dual<N> a, double s) {
  return a += s;
}
template <int N>
Dual<N> operator+(double s, Dual<N> a) {
  return a += s;
}
template <int N>
Dual<N> operator-(Dual<N> a, double s) {
  return a -= s;
}
template <int N>
Dual<N> operator-(double s, const Dual<N>& a) {
  Dual<N> r = -a;
  return r += s;
}
template <int N>
Dual<N> operator*(Dual<N> a, double s) {
  return a *= s;
}
template <int N>
Dual<N> operator*(double s, Dual<N> a) {
  return a *= s;
}
template <int N>
Dual<N> operator/(Dual<N> a, double s) {
  return a *= (1.0 / s);
}
template <int N>
Dual<N> operator/(double s, const Dual<N>& a) {
  return Dual<N>(s) /= a;
}
template <int N>
Dual<N> operator-(Dual<N> a) {
  a *= -1.0;
  return a;
}

// Value of a plain number or of a dual (used where the code branches on values).
inline double value_of(double x) { return x; }
template <int N>
double value_of(const Dual<N>& x) {
  return x.v;
}

}  // namespace rw::beam
