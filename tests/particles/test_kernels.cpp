// Per-pair physics (common/vortex_kernels.hpp) and the FP64 reference (reference_biot_savart.cpp)
// against finite differences, limits of the smoothing functions and each other.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/vortex_kernels.hpp"
#include "cpu/particles/reference_biot_savart.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles {
namespace {

using reference::Particle;

const Kernel kKernels[] = {Kernel::winckelmans_leonard, Kernel::gaussian};

// Velocity, gradient and both stretchings through the fast path's sums, in double.
struct FastResult {
  Vec3 u, transposed, classical;
  double grad[9];
};
FastResult fast_sums(Kernel k, const std::vector<Particle>& ps, const Vec3& x, const Vec3& at) {
  PairSums<double> st{}, sc{};
  Vec3 U, A;
  double M[9] = {};
  for (const Particle& p : ps) {
    const Vec3 r = x - p.x;
    double f, fp;
    if (k == Kernel::winckelmans_leonard)
      wl_factors(norm2(r), p.sigma * p.sigma, f, fp);
    else
      gaussian_factors(norm2(r), p.sigma, f, fp);
    add_transposed(r, p.alpha, at, f, fp, st);
    add_classical(r, p.alpha, at, f, fp, sc);
    add_gradient(r, p.alpha, f, fp, U, A, M);
  }
  FastResult out;
  out.u = finish_velocity(st.U);
  out.transposed = finish_transposed(st, at);
  out.classical = finish_classical(sc, at);
  finish_gradient(M, A, out.grad);
  return out;
}

// Central differences of the reference velocity: truncation (h^2/6) |u'''| with h = 1e-5 m on
// cores of 0.1..0.3 m is ~1e-9 relative, rounding ~1e-16 / 1e-5 = 1e-11: a 1e-7 relative bound
// is loose by two orders yet catches any wrong sign, factor or missing term (all O(1)).
TEST(VortexKernels, ReferenceGradientMatchesFiniteDifferences) {
  for (Kernel k : kKernels) {
    std::mt19937 rng(11);
    const auto ps = reference::from_arrays(test::random_cloud(rng, 40, 0.1, 0.3));
    for (int t = 0; t < 5; ++t) {
      const Vec3 x = test::random_point(rng, 1.0);
      const auto vg = reference::induced(k, ps, x);
      const double h = 1e-5;
      double gmax = 0.0, err = 0.0;
      for (int j = 0; j < 3; ++j) {
        Vec3 xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        const Vec3 d =
            (reference::induced(k, ps, xp).u - reference::induced(k, ps, xm).u) / (2.0 * h);
        for (int i = 0; i < 3; ++i) {
          gmax = std::max(gmax, std::abs(vg.g[i][j]));
          err = std::max(err, std::abs(d[i] - vg.g[i][j]));
        }
      }
      EXPECT_LT(err, 1e-7 * gmax) << "kernel " << int(k) << " point " << t;
    }
  }
}

// The fast path's factored sums in double reproduce the textbook formulas to rounding (1e-12
// relative: 40 terms of O(1) size in double) for W&L; the Gaussian's series inside the core is
// truncated for FP32 (3e-8 relative in f', see vortex_kernels.hpp), hence 1e-7 there.
TEST(VortexKernels, FastSumsMatchReferenceInDouble) {
  for (Kernel k : kKernels) {
    std::mt19937 rng(12);
    const auto ps = reference::from_arrays(test::random_cloud(rng, 40, 0.1, 0.3));
    for (int t = 0; t < 5; ++t) {
      // Include a point on top of a particle (r = 0 exactly) and one deep inside a core.
      const Vec3 x =
          t == 0 ? ps[3].x : (t == 1 ? ps[5].x + Vec3{1e-4, 0, 0} : test::random_point(rng, 1.0));
      const Vec3 at = test::random_point(rng, 1.0);
      const auto ref = reference::induced(k, ps, x);
      const FastResult fast = fast_sums(k, ps, x, at);
      const double tol = k == Kernel::winckelmans_leonard ? 1e-12 : 1e-7;
      EXPECT_LT(norm(fast.u - ref.u), tol * norm(ref.u));
      const Vec3 st = reference::stretching(Stretching::transposed, at, ref);
      const Vec3 sc = reference::stretching(Stretching::classical, at, ref);
      EXPECT_LT(norm(fast.transposed - st), tol * norm(st));
      EXPECT_LT(norm(fast.classical - sc), tol * norm(sc));
      double gmax = 0.0;
      for (int i = 0; i < 9; ++i) gmax = std::max(gmax, std::abs(ref.g[i / 3][i % 3]));
      for (int i = 0; i < 9; ++i) EXPECT_NEAR(fast.grad[i], ref.g[i / 3][i % 3], tol * gmax);
    }
  }
}

// Smoothing limits fix the kernels' normalisation: f(0) = (4 pi / 3) zeta(0) / sigma^3 (solid-body
// rotation inside the core: 5/2 for W&L, sqrt(2/pi)/3 for the Gaussian) and f |r|^3 -> 1 far away
// (the singular Biot-Savart law; W&L's algebraic tail is 1 + O(rho^-4): 15/(8 rho^4) -> 1e-5 at
// rho = 20; the Gaussian's is exponentially small).
TEST(VortexKernels, SmoothingLimits) {
  const double sigma = 0.2;
  const double s3 = sigma * sigma * sigma;
  double f, fp;
  wl_factors(0.0, sigma * sigma, f, fp);
  EXPECT_NEAR(f * s3, 2.5, 1e-14);
  gaussian_factors(0.0, sigma, f, fp);
  EXPECT_NEAR(f * s3, std::sqrt(2.0 / std::numbers::pi) / 3.0, 1e-14);
  const double r = 20.0 * sigma;
  wl_factors(r * r, sigma * sigma, f, fp);
  EXPECT_NEAR(f * r * r * r, 1.0, 2e-5);
  gaussian_factors(r * r, sigma, f, fp);
  EXPECT_NEAR(f * r * r * r, 1.0, 1e-14);
}

// The Gaussian switches from its series to the closed form at rho^2 = 1: both sides must agree
// there, to the series' truncation (designed for FP32: < 1e-9 relative in f, < 3e-8 in f', whose
// series converges one power slower); in float the check is at 1e-6 (a few ulp).
TEST(VortexKernels, GaussianSeriesMeetsClosedForm) {
  const double sigma = 0.3;
  for (double rho2 : {0.999999999, 1.0, 0.5, 0.01, 1e-6}) {
    double f1, fp1, f2, fp2;
    gaussian_factors(rho2 * sigma * sigma, sigma, f1, fp1);
    reference::kernel_f(Kernel::gaussian, rho2 * sigma * sigma, sigma, f2, fp2);
    EXPECT_NEAR(f1, f2, 2e-9 * std::abs(f2)) << rho2;
    EXPECT_NEAR(fp1 * kWlFprimeScale / 2.0, fp2, 5e-8 * std::abs(fp2)) << rho2;
    float ff, ffp;
    gaussian_factors(float(rho2 * sigma * sigma), float(sigma), ff, ffp);
    EXPECT_NEAR(ff, f2, 1e-6 * std::abs(f2)) << rho2;
  }
}

}  // namespace
}  // namespace rw::particles
