#pragma once
// Minimal 3-vector usable in CUDA kernels and host code alike (Eigen stays out of device code).
#include <cmath>

#include "host_device.hpp"

namespace rw {

template <class T>
struct Vec3T {
  T x{}, y{}, z{};
  RW_HD constexpr Vec3T() = default;
  RW_HD constexpr Vec3T(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
  template <class U>
  RW_HD explicit constexpr Vec3T(const Vec3T<U>& o) : x(T(o.x)), y(T(o.y)), z(T(o.z)) {}
  RW_HD Vec3T& operator+=(const Vec3T& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  RW_HD Vec3T& operator-=(const Vec3T& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  RW_HD Vec3T& operator*=(T s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  RW_HD T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  RW_HD const T& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class T>
RW_HD Vec3T<T> operator+(Vec3T<T> a, const Vec3T<T>& b) {
  return a += b;
}
template <class T>
RW_HD Vec3T<T> operator-(Vec3T<T> a, const Vec3T<T>& b) {
  return a -= b;
}
template <class T>
RW_HD Vec3T<T> operator-(const Vec3T<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
RW_HD Vec3T<T> operator*(Vec3T<T> a, T s) {
  return a *= s;
}
template <class T>
RW_HD Vec3T<T> operator*(T s, Vec3T<T> a) {
  return a *= s;
}
template <class T>
RW_HD Vec3T<T> operator/(Vec3T<T> a, T s) {
  return a *= (T(1) / s);
}
template <class T>
RW_HD T dot(const Vec3T<T>& a, const Vec3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
RW_HD Vec3T<T> cross(const Vec3T<T>& a, const Vec3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
RW_HD T norm2(const Vec3T<T>& a) {
  return dot(a, a);
}
template <class T>
RW_HD T norm(const Vec3T<T>& a) {
  return std::sqrt(dot(a, a));
}

using Vec3 = Vec3T<double>;
using Vec3f = Vec3T<float>;

}  // namespace rw
