#pragma once
// Per-pair physics of the regularised vortex-particle method, written once for the CPU loops and
// the CUDA kernels (RW_HD). Winckelmans & Leonard, J. Comput. Phys. 109 (1993), eqs. (10)-(24).
//
// For a target point x and a source particle (alpha_s, sigma_s), r = x - x_s:
//   u_i      = -(1/4pi) f(|r|^2) (r x alpha_s)_i
//   du_i/dxj = -(1/4pi) [ 2 f'(|r|^2) r_j (r x alpha_s)_i + f eps_ijl alpha_s,l ]
// Constant factors stay out of the pair loop: a loop accumulates raw sums
//   U = sum f c,   A = sum f alpha_s,   G = sum (2 f') s r     with c = r x alpha_s,
// where s = alpha_t . c (transposed stretching) or the pair's c is weighted by 2f'(r . alpha_t)
// (classical), and finish_*() applies -1/(4 pi) once per target:
//   u                      = -(1/4pi) U
//   transposed  dalpha/dt  = alpha_t,j du_j/dx_i = -(1/4pi) [ G - alpha_t x A ]
//   classical   dalpha/dt  = alpha_t,j du_i/dx_j = -(1/4pi) [ G + alpha_t x A ]
//   gradient    du_i/dx_j  = -(1/4pi) [ M_ij + eps_ijl A_l ],  M_ij = sum 2f' c_i r_j
//
// Flop counts per pair (FMA = 2 flops, rsqrt = 1, as the cuda-samples n-body counts its pairs),
// for the Winckelmans-Leonard kernel with the powers of 1/sqrt(r^2 + sigma^2) built by multiplies:
//   velocity only                 31   (r 3, |r|^2 5, d 1, rsqrt 1, powers 3, f 3, c 9, U 6)
//   velocity + stretching         53   (+ power 1, f' 3, A 6, s 5, 2f' s 1, G 6)
//   velocity + full gradient      62   (+ power 1, f' 3, A 6, 2f' r_j 3, M 18)
// The Gaussian kernel adds exp and erf (counted by the benchmarks as the same 31/53/62: its
// throughput is quoted per pair, its flop rate is not claimed).
#include <cmath>

#include "common/host_device.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

inline constexpr int kFlopsVelocity = 31;
inline constexpr int kFlopsVelocityStretching = 53;
inline constexpr int kFlopsVelocityGradient = 62;
inline constexpr double kInvFourPi = 0.079577471545947667884;  // 1 / (4 pi)

// 1/sqrt(v): the hardware approximation (rsqrtf, 2 ulp) on the device, a correctly rounded
// divide and square root on the host (vectorised by the compiler).
RW_HD float inv_sqrt(float v) {
#if defined(__CUDA_ARCH__)
  return rsqrtf(v);
#else
  return 1.0f / std::sqrt(v);
#endif
}
RW_HD double inv_sqrt(double v) { return 1.0 / std::sqrt(v); }

// Winckelmans-Leonard high-order algebraic kernel (W&L 1993, eq. 24):
//   f   = (|r|^2 + 5/2 s^2) / (|r|^2 + s^2)^(5/2),    s^2 = sigma^2
//   2f' = -(3 |r|^2 + 21/2 s^2) / (|r|^2 + s^2)^(7/2) = -3 (d + 5/2 s^2) / d^(7/2), d = |r|^2 + s^2
// The factor -3 of 2f' is applied by the callers once per target (finish_*), so fp below is
// (d + 5/2 s^2) d^(-7/2) and the sums G, M carry a factor -1/3 (see kWlFprimeScale).
inline constexpr double kWlFprimeScale = -3.0;
template <class T>
RW_HD void wl_factors(T r2, T s2, T& f, T& fp) {
  const T d = r2 + s2;
  const T inv = inv_sqrt(d);
  const T inv2 = inv * inv;
  const T inv5 = inv2 * inv2 * inv;
  f = (d + T(1.5) * s2) * inv5;
  fp = (d + T(2.5) * s2) * (inv5 * inv2);
}
template <class T>
RW_HD T wl_f(T r2, T s2) {
  const T d = r2 + s2;
  const T inv = inv_sqrt(d);
  const T inv2 = inv * inv;
  return (d + T(1.5) * s2) * (inv2 * inv2 * inv);
}

// Gaussian kernel (W&L 1993, eq. 22), rho = |r| / sigma:
//   f   = [erf(rho/sqrt2) - sqrt(2/pi) rho exp(-rho^2/2)] / |r|^3
//   2f' = [sqrt(2/pi) exp(-rho^2/2) / sigma^3 - 3 f] / |r|^2
// Both lose all digits to cancellation as rho -> 0, so below rho^2 = 1 they come from the series
//   f = sqrt(2/pi) / sigma^3 sum_k (-1/2)^k rho^(2k) / (k! (2k+3)),
// 9 terms: truncation below 1e-9 relative in f and 3e-8 in f' for rho^2 < 1, under FP32's
// 6e-8, which is the precision the kernels run in. fp is returned with the same -1/3
// scaling as the WL kernel, i.e. fp = 2f' / kWlFprimeScale, so one finish_* serves both.
template <class T>
RW_HD void gaussian_factors(T r2, T sigma, T& f, T& fp) {
  constexpr T sqrt_2_over_pi = T(0.79788456080286535588);
  const T s2 = sigma * sigma;
  const T inv_s3 = T(1) / (s2 * sigma);
  const T rho2 = r2 / s2;
  if (rho2 < T(1)) {
    // Horner in rho^2 for sum a_k rho^2k and its derivative sum k a_k rho^2(k-1).
    // a_k = (-1/2)^k / (k! (2k+3)).
    constexpr T a[9] = {T(1.0 / 3.0),      T(-1.0 / 10.0),       T(1.0 / 56.0),
                        T(-1.0 / 432.0),   T(1.0 / 4224.0),      T(-1.0 / 49920.0),
                        T(1.0 / 691200.0), T(-1.0 / 10967040.0), T(1.0 / 196116480.0)};
    T s = a[8];
    T ds = T(8) * a[8];
    for (int k = 7; k >= 1; --k) {
      s = s * rho2 + a[k];
      ds = ds * rho2 + T(k) * a[k];
    }
    s = s * rho2 + a[0];
    f = sqrt_2_over_pi * inv_s3 * s;
    // 2 f' = 2 df/d(r^2) = 2 sqrt(2/pi)/sigma^5 sum k a_k rho^2(k-1)
    const T two_fprime = T(2) * sqrt_2_over_pi * inv_s3 / s2 * ds;
    fp = two_fprime / T(kWlFprimeScale);
    return;
  }
  const T r = std::sqrt(r2);
  const T rho = r / sigma;
  const T g = sqrt_2_over_pi * std::exp(T(-0.5) * rho2);
  f = (std::erf(rho * T(0.70710678118654752440)) - g * rho) / (r2 * r);
  fp = ((g * inv_s3 - T(3) * f) / r2) / T(kWlFprimeScale);
}

// Raw per-target sums of one all-pairs pass.
template <class T>
struct PairSums {
  Vec3T<T> U, A, G;
};

// Adds one source to the sums: velocity only.
template <class T>
RW_HD void add_velocity(const Vec3T<T>& r, const Vec3T<T>& alpha_s, T f, Vec3T<T>& U) {
  const Vec3T<T> c = cross(r, alpha_s);
  U += f * c;
}

// Adds one source: velocity and transposed stretching of the target strength alpha_t.
template <class T>
RW_HD void add_transposed(const Vec3T<T>& r, const Vec3T<T>& alpha_s, const Vec3T<T>& alpha_t, T f,
                          T fp, PairSums<T>& s) {
  const Vec3T<T> c = cross(r, alpha_s);
  s.U += f * c;
  s.A += f * alpha_s;
  s.G += (fp * dot(alpha_t, c)) * r;
}

// Adds one source: velocity and classical stretching of alpha_t.
template <class T>
RW_HD void add_classical(const Vec3T<T>& r, const Vec3T<T>& alpha_s, const Vec3T<T>& alpha_t, T f,
                         T fp, PairSums<T>& s) {
  const Vec3T<T> c = cross(r, alpha_s);
  s.U += f * c;
  s.A += f * alpha_s;
  s.G += (fp * dot(r, alpha_t)) * c;
}

// Adds one source: velocity and the full gradient sum M_ij (row-major, 9 entries).
template <class T>
RW_HD void add_gradient(const Vec3T<T>& r, const Vec3T<T>& alpha_s, T f, T fp, Vec3T<T>& U,
                        Vec3T<T>& A, T* M) {
  const Vec3T<T> c = cross(r, alpha_s);
  U += f * c;
  A += f * alpha_s;
  const Vec3T<T> q = fp * r;
  M[0] += c.x * q.x;
  M[1] += c.x * q.y;
  M[2] += c.x * q.z;
  M[3] += c.y * q.x;
  M[4] += c.y * q.y;
  M[5] += c.y * q.z;
  M[6] += c.z * q.x;
  M[7] += c.z * q.y;
  M[8] += c.z * q.z;
}

// Velocity from the raw sum U.
template <class T>
RW_HD Vec3T<T> finish_velocity(const Vec3T<T>& U) {
  return U * T(-kInvFourPi);
}

// d(alpha_t)/dt from the raw sums (see the header comment for the signs).
template <class T>
RW_HD Vec3T<T> finish_transposed(const PairSums<T>& s, const Vec3T<T>& alpha_t) {
  return (s.G * T(kWlFprimeScale) - cross(alpha_t, s.A)) * T(-kInvFourPi);
}
template <class T>
RW_HD Vec3T<T> finish_classical(const PairSums<T>& s, const Vec3T<T>& alpha_t) {
  return (s.G * T(kWlFprimeScale) + cross(alpha_t, s.A)) * T(-kInvFourPi);
}

// du_i/dx_j (row-major) from M and A: -(1/4pi) [ -3 M_ij + eps_ijl A_l ].
template <class T>
RW_HD void finish_gradient(const T* M, const Vec3T<T>& A, T* grad) {
  const T k = T(-kInvFourPi);
  const T m = T(kWlFprimeScale);
  grad[0] = k * (m * M[0]);
  grad[1] = k * (m * M[1] + A.z);
  grad[2] = k * (m * M[2] - A.y);
  grad[3] = k * (m * M[3] - A.z);
  grad[4] = k * (m * M[4]);
  grad[5] = k * (m * M[5] + A.x);
  grad[6] = k * (m * M[6] + A.y);
  grad[7] = k * (m * M[7] - A.x);
  grad[8] = k * (m * M[8]);
}

}  // namespace rw::particles
