// Far-wake merging of neighbouring particles along a filament (wake_merging.hpp).
//
// One merge of particles i, j: a = |alpha_i| + |alpha_j|, w_k = |alpha_k| / a,
// t_k = alpha_k / |alpha_k|, d = x_i - x_j, x_c = w_i x_i + w_j x_j.
//
// Total vorticity: alpha_i + alpha_j, exact (up to rounding to float storage).
//
// Linear impulse I = 1/2 sum x x alpha: with x_c - x_i = -w_j d and x_c - x_j = w_i d,
//   dI = 1/2 [(x_c - x_i) x alpha_i + (x_c - x_j) x alpha_j]
//      = 1/2 (|alpha_i| |alpha_j| / a) d x (t_j - t_i),
// zero for parallel strengths (a straight filament) and, along a filament that turns by an angle
// phi between neighbours, of size 1/4 |alpha| d phi: second order in the spacing (a regular polygon
// ring keeps cos^2(phi/2) of its impulse).
//
// Core: for an isotropic core zeta_sigma, int (e.y)^2 zeta_sigma(y) dy = m sigma^2 along any axis
// e, with m = 1 for the Gaussian and m = 1/2 for Winckelmans-Leonard (whose full second moment is
// 3/2 sigma^2). The pair's |alpha|-weighted second moment about x_c along its axis is
//   sum_k w_k m sigma_k^2 + w_i w_j^2 d^2 + w_j w_i^2 d^2
//      = m (w_i sigma_i^2 + w_j sigma_j^2) + w_i w_j d^2,
// so sigma^2 = w_i sigma_i^2 + w_j sigma_j^2 + w_i w_j d^2 conserves it exactly for the Gaussian
// and up to the factor 1/m otherwise. The far field does not depend on that choice: the isotropic
// part of the second moment multiplies laplace(1/r) = 0, and outside the core the kernels differ
// from 1/r^3 only by exp(-r^2 / 2 sigma^2) (Gaussian) or 15/8 (sigma/r)^4 (W&L). What the choice
// does fix is that the merged core covers the pair, w_i w_j d^2 <= sigma^2, which ties d to theta.
//
// Velocity error at a point P on the sphere, r = |P - x_c| >= D. Expand the pair's singular field
// (1/4 pi) sum alpha_k x g(P - x_k), g(r) = r / |r|^3, about x_c:
// - first order: (1/4 pi) (|alpha_i| |alpha_j| / a) (t_i - t_j) x (d.grad) g, and
//   |(n.grad) g| <= 2 / r^3, so relative to a / (4 pi r^2) at most
//   2 w_i w_j d |t_i - t_j| / r <= sigma theta / r <= theta^2
//   (sqrt(w_i w_j) <= 1/2, sqrt(w_i w_j) d <= sigma, |t_i - t_j| <= theta, sigma <= theta D);
// - second order: 1/2 sum |alpha_k| |x_k - x_c|^2 |(n.grad)^2 g|, and |(n.grad)^2 g| <= 6 / r^4
//   (n along r), so relative 3 w_i w_j d^2 / r^2 <= 3 sigma^2 / r^2 <= 3 theta^2.
// Each merge thus changes the velocity anywhere on the sphere by at most ~4 theta^2 of its
// |alpha| / (4 pi r^2), plus O(theta^3). The parallel test is what keeps the first-order term at
// theta^2: strengths of opposite sign, as where shed vorticity changes sign, are never merged.
#include "cpu/particles/wake_merging.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace rw::particles {
namespace {

struct Merged {
  Vec3 x, alpha;
  double sigma, birth_time;
};

// The merged particle of i and j, or false when the pair fails a criterion.
bool try_merge(const ParticleArrays& c, std::size_t i, std::size_t j, const MergeCriteria& crit,
               Merged& out) {
  const Vec3 ai = c.alpha(i), aj = c.alpha(j);
  const double ni = norm(ai), nj = norm(aj);
  if (!(ni > 0.0) || !(nj > 0.0)) return false;  // also rejects NaN
  const Vec3 xi = c.position(i), xj = c.position(j);
  const double si = c.sigma[i], sj = c.sigma[j];
  const double d2 = norm2(xi - xj);
  const double smax = std::max(si, sj);
  if (!(d2 <= 4.0 * smax * smax)) return false;
  if (!(norm(ai / ni - aj / nj) <= crit.theta)) return false;
  const double a = ni + nj, wi = ni / a, wj = nj / a;
  out.x = wi * xi + wj * xj;
  const double D = norm(out.x - crit.centre) - crit.radius;
  if (!(D > 0.0)) return false;
  out.sigma = std::sqrt(wi * si * si + wj * sj * sj + wi * wj * d2);
  if (!(out.sigma <= crit.theta * D)) return false;
  out.alpha = ai + aj;
  out.birth_time = wi * double(c.birth_time[i]) + wj * double(c.birth_time[j]);
  return true;
}

}  // namespace

MergeCounts merge_far_wake(ParticleArrays& cloud, const MergeCriteria& crit) {
  if (!(crit.radius >= 0.0))
    throw InputError("merge_far_wake: radius = " + std::to_string(crit.radius) +
                     ": expected a value >= 0 (m)");
  if (!(crit.theta > 0.0))
    throw InputError("merge_far_wake: theta = " + std::to_string(crit.theta) +
                     ": expected a value > 0");
  const std::size_t n = cloud.size();
  MergeCounts counts{n, n};
  if (n < 2) return counts;

  // Filaments as runs of one tag in birth order; the stable sort keeps the input order of equal
  // birth times, which is the spanwise order of a shed strip's particles.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    if (cloud.tag[p] != cloud.tag[q]) return cloud.tag[p] < cloud.tag[q];
    return cloud.birth_time[p] < cloud.birth_time[q];
  });

  std::vector<std::uint8_t> removed(n, 0);
  std::size_t merges = 0;
  Merged m;
  for (std::size_t k = 0; k + 1 < n;) {
    const std::size_t i = order[k], j = order[k + 1];
    if (cloud.tag[i] != cloud.tag[j] || !try_merge(cloud, i, j, crit, m)) {
      ++k;
      continue;
    }
    // The merged particle replaces i in place; later pairs never read i or j again.
    cloud.x[i] = float(m.x.x);
    cloud.y[i] = float(m.x.y);
    cloud.z[i] = float(m.x.z);
    cloud.alpha_x[i] = float(m.alpha.x);
    cloud.alpha_y[i] = float(m.alpha.y);
    cloud.alpha_z[i] = float(m.alpha.z);
    cloud.sigma[i] = float(m.sigma);
    cloud.birth_time[i] = float(m.birth_time);
    removed[j] = 1;
    ++merges;
    k += 2;
  }
  if (merges == 0) return counts;

  std::size_t w = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (removed[r]) continue;
    if (w != r) {
      cloud.x[w] = cloud.x[r];
      cloud.y[w] = cloud.y[r];
      cloud.z[w] = cloud.z[r];
      cloud.alpha_x[w] = cloud.alpha_x[r];
      cloud.alpha_y[w] = cloud.alpha_y[r];
      cloud.alpha_z[w] = cloud.alpha_z[r];
      cloud.sigma[w] = cloud.sigma[r];
      cloud.tag[w] = cloud.tag[r];
      cloud.birth_time[w] = cloud.birth_time[r];
    }
    ++w;
  }
  cloud.resize(w);
  counts.after = w;
  return counts;
}

}  // namespace rw::particles
