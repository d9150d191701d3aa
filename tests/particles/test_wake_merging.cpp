// Far-wake merging: the merged particle's formulas, conservation of vorticity and impulse, the
// criteria that forbid a merge, and the velocity the rotor's sphere feels before and after.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "common/error.hpp"
#include "common/particle_engine.hpp"
#include "cpu/particles/reference_biot_savart.hpp"
#include "cpu/particles/wake_merging.hpp"
#include "tests/particles/particle_clouds.hpp"

namespace rw::particles::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoTheta = std::numeric_limits<double>::infinity();

Vec3 total_vorticity(const ParticleArrays& a) {
  Vec3 s;
  for (std::size_t i = 0; i < a.size(); ++i) s += a.alpha(i);
  return s;
}
double abs_vorticity(const ParticleArrays& a) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += norm(a.alpha(i));
  return s;
}
Vec3 linear_impulse(const ParticleArrays& a) {
  Vec3 s;
  for (std::size_t i = 0; i < a.size(); ++i) s += 0.5 * cross(a.position(i), a.alpha(i));
  return s;
}
// 1/2 sum |x||alpha|: the scale of the rounding of the impulse's terms.
double impulse_scale(const ParticleArrays& a) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += 0.5 * norm(a.position(i)) * norm(a.alpha(i));
  return s;
}

// A filament of n particles along x0 + s e, spacings h (1 +- jitter) and strengths
// gamma * spacing * (1 +- jitter) along e, cores sigma, birth times 0, 1, 2, ... s.
void add_straight_filament(ParticleArrays& a, std::mt19937& rng, const Vec3& x0, const Vec3& e,
                           double h, double gamma, double sigma, std::size_t n, double jitter,
                           int tag) {
  std::uniform_real_distribution<double> u(1.0 - jitter, 1.0 + jitter);
  double s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double hk = h * u(rng);
    a.push_back(x0 + s * e, gamma * hk * u(rng) * e, sigma, tag, double(k));
    s += hk;
  }
}

// Points on the sphere (centre c, radius R), a Fibonacci lattice.
std::vector<Vec3> sphere_points(const Vec3& c, double R, int n) {
  std::vector<Vec3> p(n);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n, r = std::sqrt(1.0 - z * z);
    p[k] = c + R * Vec3{r * std::cos(golden * k), r * std::sin(golden * k), z};
  }
  return p;
}

// max over points P of |u_after(P) - u_before(P)| / S(P), S(P) = sum_p |alpha_p| / (4 pi |P -
// x_p|^2): the error against the size the field could have at P, which is what the bound of
// wake_merging.cpp (~4 theta^2 of the merged pairs' share of S) is written in.
double sphere_velocity_error(const ParticleArrays& before, const ParticleArrays& after,
                             const std::vector<Vec3>& points) {
  const auto pb = reference::from_arrays(before), pa = reference::from_arrays(after);
  double worst = 0.0;
  for (const Vec3& P : points) {
    const Vec3 ub = reference::induced(Kernel::winckelmans_leonard, pb, P).u;
    const Vec3 ua = reference::induced(Kernel::winckelmans_leonard, pa, P).u;
    double S = 0.0;
    for (const auto& p : pb) S += norm(p.alpha) / (4.0 * kPi * norm2(P - p.x));
    worst = std::max(worst, norm(ua - ub) / S);
  }
  return worst;
}

bool same_particle(const ParticleArrays& a, std::size_t i, const ParticleArrays& b, std::size_t j) {
  return a.x[i] == b.x[j] && a.y[i] == b.y[j] && a.z[i] == b.z[j] && a.alpha_x[i] == b.alpha_x[j] &&
         a.alpha_y[i] == b.alpha_y[j] && a.alpha_z[i] == b.alpha_z[j] && a.sigma[i] == b.sigma[j] &&
         a.tag[i] == b.tag[j] && a.birth_time[i] == b.birth_time[j];
}
bool same_cloud(const ParticleArrays& a, const ParticleArrays& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_particle(a, i, b, i)) return false;
  return true;
}

MergeCriteria unit_sphere(double theta = 0.15) { return {Vec3{}, 1.0, theta}; }

// Two parallel particles of one filament and a third of the same tag given first in the input
// but born last: the pair merges into the slot of its earlier-born member, the third keeps its
// place. Values against the formulas worked by hand (weights 1/4, 3/4; d = 0.125 m, inputs exact in
// float): float storage of the result, so 1e-6 relative.
TEST(WakeMerging, MergedPairMatchesHandComputedParticle) {
  ParticleArrays a;
  a.push_back({20.0, 0.0, 0.0}, {0.0, 0.0, 3.0}, 0.1, 4, 2.0);     // born last
  a.push_back({10.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.08, 4, 0.0);    // i, w = 1/4
  a.push_back({10.125, 0.0, 0.0}, {0.0, 0.0, 3.0}, 0.06, 4, 1.0);  // j, w = 3/4
  const MergeCounts c = merge_far_wake(a, unit_sphere());
  EXPECT_EQ(c.before, 3u);
  ASSERT_EQ(c.after, 2u);
  EXPECT_FLOAT_EQ(a.x[0], 20.0f);  // unmerged, in place
  EXPECT_NEAR(a.x[1], 10.09375, 1e-6 * 10.09375);
  EXPECT_FLOAT_EQ(a.alpha_z[1], 4.0f);
  const double s2 = 0.25 * 0.08 * 0.08 + 0.75 * 0.06 * 0.06 + 0.25 * 0.75 * 0.125 * 0.125;
  EXPECT_NEAR(a.sigma[1], std::sqrt(s2), 1e-6 * std::sqrt(s2));
  EXPECT_NEAR(a.birth_time[1], 0.75, 1e-6);
  EXPECT_EQ(a.tag[1], 4);
}

// Eight straight filaments (random directions, 60 jittered particles each, 12-18 m from a unit
// sphere, shuffled so that the grouping by tag and the sort by birth time are exercised). Total
// vorticity: each merge rounds alpha_i + alpha_j to float once, ~6e-8 of |alpha|, so the sum moves
// by less than 1e-6 of sum |alpha|. Linear impulse: exact for parallel strengths, so only the
// rounding of the stored position and strength remains, a few 1e-7 of 1/2 sum |x||alpha|:
// 1e-6 of it.
TEST(WakeMerging, StraightFilamentsConserveVorticityAndImpulse) {
  std::mt19937 rng(7);
  ParticleArrays a;
  for (int f = 0; f < 8; ++f) {
    const Vec3 x0 = random_point(rng, 1.0), e = random_point(rng, 1.0);
    add_straight_filament(a, rng, 15.0 * x0 / norm(x0), e / norm(e), 0.05, 1.0 + f, 0.075, 60, 0.2,
                          f);
  }
  std::vector<std::size_t> perm(a.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), rng);
  ParticleArrays s;
  for (std::size_t i : perm)
    s.push_back(a.position(i), a.alpha(i), a.sigma[i], a.tag[i], a.birth_time[i]);
  const Vec3 w0 = total_vorticity(s), I0 = linear_impulse(s);
  const double abs0 = abs_vorticity(s), scale0 = impulse_scale(s);
  const MergeCounts c = merge_far_wake(s, unit_sphere());
  const double dw = norm(total_vorticity(s) - w0) / abs0;
  const double dI = norm(linear_impulse(s) - I0) / scale0;
  std::printf("[measured] %zu -> %zu particles; vorticity %.2e, impulse %.2e (relative)\n",
              c.before, c.after, dw, dI);
  EXPECT_EQ(c.after, 8u * 30u);  // every filament halves: all pairs pass the criteria
  EXPECT_LT(dw, 1e-6);
  EXPECT_LT(dI, 1e-6);
}

// A ring (n = 100 particles, R = 2 m, 20 m above a unit sphere) merged once is the regular
// polygon of n/2 particles at radius R cos(phi/2) with strengths 2 Gamma h cos(phi/2),
// phi = 2 pi / n: it keeps exactly cos^2(phi/2) of its impulse (wake_merging.cpp: each merge
// changes I by 1/2 (|alpha_i| |alpha_j| / a) d x (t_j - t_i), second order in the turning angle).
// The loss must match sin^2(phi/2) = 9.9e-4 to 1e-5 (FP32 storage 20 m out: a few 1e-7).
TEST(WakeMerging, RingLosesSecondOrderImpulse) {
  ParticleArrays a;
  const std::size_t n = 100;
  add_ring(a, 2.0, 1.0, 0.15, n, 20.0, 0);
  for (std::size_t i = 0; i < n; ++i) a.birth_time[i] = float(i);
  const double I0 = linear_impulse(a).z;
  const MergeCounts c = merge_far_wake(a, unit_sphere());
  ASSERT_EQ(c.after, n / 2);
  const double lost = 1.0 - linear_impulse(a).z / I0, expected = std::pow(std::sin(kPi / n), 2);
  std::printf("[measured] ring impulse lost %.6e, predicted sin^2(phi/2) %.6e\n", lost, expected);
  EXPECT_NEAR(lost, expected, 1e-5);
  EXPECT_LT(norm(total_vorticity(a)), 1e-6 * abs_vorticity(a));
}

// A radial filament from inside the unit sphere out to 30 m. No particle inside the sphere, or
// at a distance D where the merged core would exceed theta D, takes part: every input particle
// there is found unchanged in the output, and every new particle satisfies both criteria.
TEST(WakeMerging, NothingMergedInsideSphereOrTooClose) {
  std::mt19937 rng(3);
  ParticleArrays a;
  const Vec3 e = Vec3{1.0, 0.3, 0.2} / norm(Vec3{1.0, 0.3, 0.2});
  add_straight_filament(a, rng, 0.2 * e, e, 0.05, 1.0, 0.075, 600, 0.2, 1);
  const MergeCriteria crit = unit_sphere(0.15);
  const ParticleArrays in = a;
  merge_far_wake(a, crit);
  ASSERT_LT(a.size(), in.size());
  std::size_t kept_near = 0, near = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    // Closer than this, even the smallest possible merged core (0.075 m) fails sigma <= theta D,
    // with D at most one neighbour distance (2 sigma = 0.15 m) beyond the particle's own.
    if (norm(in.position(i)) - crit.radius > 0.075 / crit.theta - 0.15) continue;
    ++near;
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (same_particle(in, i, a, j)) {
        ++kept_near;
        break;
      }
    }
  }
  EXPECT_EQ(kept_near, near);
  for (std::size_t j = 0; j < a.size(); ++j) {
    bool original = false;
    for (std::size_t i = 0; i < in.size() && !original; ++i) original = same_particle(in, i, a, j);
    if (original) continue;
    const double D = norm(a.position(j)) - crit.radius;
    EXPECT_GT(D, 0.0);
    EXPECT_LE(a.sigma[j], crit.theta * D * (1.0 + 1e-6));
  }
  // A filament wholly inside, and one just outside (D ~ 0.1 m, sigma 0.075 m), stay as they are.
  for (double r0 : {0.1, 1.05}) {
    ParticleArrays b;
    add_straight_filament(b, rng, Vec3{r0, 0.0, 0.0}, Vec3{0.0, 1.0, 0.0}, 0.05, 1.0, 0.075, 10,
                          0.2, 2);
    const ParticleArrays b0 = b;
    EXPECT_EQ(merge_far_wake(b, crit).after, b0.size()) << "r0 " << r0;
    EXPECT_TRUE(same_cloud(b, b0)) << "r0 " << r0;
  }
}

// Pairs far from the sphere that fail one criterion each: neighbours stretched apart (d just over
// 2 max sigma; just under merges), different tags at the same place, opposite strengths, a zero
// strength.
TEST(WakeMerging, PairsFailingACriterionAreNotMerged) {
  const auto pair = [](double d, Vec3 a1, int tag1, double sigma1) {
    ParticleArrays p;
    p.push_back({20.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0.1, 0, 0.0);
    p.push_back({20.0, 0.0, d}, a1, sigma1, tag1, 1.0);
    return merge_far_wake(p, unit_sphere()).after;
  };
  EXPECT_EQ(pair(0.201, {0.0, 0.0, 1.0}, 0, 0.05), 2u);  // d > 2 max sigma = 0.2
  EXPECT_EQ(pair(0.199, {0.0, 0.0, 1.0}, 0, 0.05), 1u);  // d < 2 max sigma
  EXPECT_EQ(pair(0.0, {0.0, 0.0, 1.0}, 1, 0.1), 2u);     // other tag
  EXPECT_EQ(pair(0.05, {0.0, 0.0, -1.0}, 0, 0.1), 2u);   // antiparallel
  EXPECT_EQ(pair(0.05, {0.0, 0.0, 0.0}, 0, 0.1), 2u);    // zero strength
  EXPECT_EQ(pair(0.05, {0.0, 0.14, 1.0}, 0, 0.1), 1u);   // 8 deg apart: |t_i - t_j| < 0.15
  EXPECT_EQ(pair(0.05, {0.0, 0.16, 1.0}, 0, 0.1), 2u);   // 9 deg: |t_i - t_j| > 0.15
  ParticleArrays bad;
  EXPECT_THROW(merge_far_wake(bad, {Vec3{}, 1.0, 0.0}), InputError);
  EXPECT_THROW(merge_far_wake(bad, {Vec3{}, -1.0, 0.1}), InputError);
}

// A straight filament of 101 particles far out, spacing h = 0.05 m, sigma = 1.5 h. One pass merges
// 50 pairs and leaves the last particle alone (51), the second 25 pairs (26); each pass doubles
// the spacing while sigma^2 grows by (spacing/2)^2, so at the third the interior pairs (4h apart,
// 2 sigma = 3.7h) fail the neighbour test and only the straggler (2.5h from its neighbour) merges
// (25); the fourth merges nothing and leaves the cloud bit for bit as it was.
// A shed strip (three particles of one tag and one birth time) merges in input order.
TEST(WakeMerging, OnePassAtMostHalvesAndRepeatedPassesStop) {
  std::mt19937 rng(5);
  ParticleArrays a;
  add_straight_filament(a, rng, {20.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.05, 1.0, 0.075, 101, 0.0, 0);
  std::vector<std::size_t> counts{a.size()};
  for (int pass = 0; pass < 20; ++pass) {
    const ParticleArrays prev = a;
    const MergeCounts c = merge_far_wake(a, unit_sphere());
    EXPECT_GE(c.after, (c.before + 1) / 2);
    if (c.after == c.before) {
      EXPECT_TRUE(same_cloud(a, prev));
      break;
    }
    counts.push_back(c.after);
  }
  std::printf("[measured] filament counts:");
  for (std::size_t n : counts) std::printf(" %zu", n);
  std::printf("\n");
  EXPECT_EQ(counts, (std::vector<std::size_t>{101, 51, 26, 25}));

  ParticleArrays strip;
  for (int k = 0; k < 3; ++k)
    strip.push_back({20.0, 0.05 * k, 0.0}, {0.0, 1e-3, 0.0}, 0.05, 9, 1.0);
  ASSERT_EQ(merge_far_wake(strip, unit_sphere()).after, 2u);
  EXPECT_NEAR(strip.y[0], 0.025, 1e-7);
  EXPECT_NEAR(strip.y[1], 0.1, 1e-7);
}

// The worst case of the opening criterion: a short filament (8 jittered particles, spacing
// h = 0.05 m, sigma = 1.5 h: every merged core is ~1.05 sigma) tangential to the sphere, placed for
// each theta so that its largest merged core is 0.95 theta D: every pair merges at the edge of the
// criterion. The error on the sphere must stay below the bound 4 theta^2 of wake_merging.cpp
// (measured ~0.1 theta^2: the bound takes the worst direction for every term) and, the geometry
// scaling like 1/theta, fall like theta^2. The O(theta^3) rest lowers the observed order by ~0.1 at
// theta = 0.1 (measured 1.83, then 1.95): order in [1.75, 2.25] per halving of theta.
TEST(WakeMerging, VelocityErrorAtTheCriterionEdgeScalesLikeThetaSquared) {
  const std::vector<Vec3> points = sphere_points({}, 1.0, 400);
  const Vec3 radial{0.6, 0.0, 0.8}, along{0.0, 1.0, 0.0};
  const double thetas[3] = {0.1, 0.05, 0.025};
  double err[3];
  for (int k = 0; k < 3; ++k) {
    const auto filament = [&](const Vec3& x0) {
      std::mt19937 rng(11);  // the same filament at every distance
      ParticleArrays f;
      add_straight_filament(f, rng, x0, along, 0.05, 1.0, 0.075, 8, 0.2, 0);
      return f;
    };
    ParticleArrays probe = filament({});
    merge_far_wake(probe, {Vec3{0.0, 0.0, -1e9}, 0.0, 1.0});  // every pair merges
    const double smax = *std::max_element(probe.sigma.begin(), probe.sigma.end());
    const double D = smax / (0.95 * thetas[k]);
    ParticleArrays a = filament((1.0 + D) * radial - 0.175 * along);
    const ParticleArrays before = a;
    ASSERT_EQ(merge_far_wake(a, unit_sphere(thetas[k])).after, 4u) << "theta " << thetas[k];
    err[k] = sphere_velocity_error(before, a, points);
    std::printf("[measured] theta %.3f: D %.3f m, error %.3e = %.3f theta^2\n", thetas[k], D,
                err[k], err[k] / (thetas[k] * thetas[k]));
    EXPECT_LT(err[k], 4.0 * thetas[k] * thetas[k]);
  }
  for (int k = 0; k < 2; ++k) {
    const double order = std::log2(err[k] / err[k + 1]);
    std::printf("[measured] observed order %.2f\n", order);
    EXPECT_GT(order, 1.75);
    EXPECT_LT(order, 2.25);
  }
}

// A realistic far wake: a jittered radial filament from just outside the unit sphere (D = 0.05 m)
// to 30 m. With the criterion the error on the sphere is below 4 theta^2 and falls faster than
// theta (measured: about like theta^2). Without it (theta = infinity: pairs next to the sphere
// merge too, d ~ D) the error is more than 10 times that at theta = 0.2 (measured ~50): the test
// sees the criterion at work.
TEST(WakeMerging, VelocityErrorOnSphereNeedsTheOpeningCriterion) {
  const std::vector<Vec3> points = sphere_points({}, 1.0, 400);
  const Vec3 e = Vec3{1.0, 0.3, 0.2} / norm(Vec3{1.0, 0.3, 0.2});
  std::mt19937 rng(13);
  ParticleArrays before;
  add_straight_filament(before, rng, 1.05 * e, e, 0.05, 1.0, 0.075, 580, 0.2, 0);
  double err[3];
  const double thetas[3] = {0.2, 0.1, kNoTheta};
  for (int k = 0; k < 3; ++k) {
    ParticleArrays a = before;
    const MergeCounts c = merge_far_wake(a, unit_sphere(thetas[k]));
    err[k] = sphere_velocity_error(before, a, points);
    std::printf("[measured] theta %.3g: %zu -> %zu, error %.3e\n", thetas[k], c.before, c.after,
                err[k]);
  }
  EXPECT_LT(err[0], 4.0 * 0.2 * 0.2);
  EXPECT_LT(err[1], 4.0 * 0.1 * 0.1);
  EXPECT_LT(err[1], 0.5 * err[0]);
  EXPECT_GT(err[2], 10.0 * err[0]);
}

// A thin ring (R = 1 m, Gamma = 1 m^2/s, sigma = 0.1 m, 252 particles, h = sigma/4) 10 m above a
// unit sphere, merged once (126 particles, h = sigma/2), travels for 0.5 s (Heun, dt = 0.01 s) on
// the CPU engine. The merged cores are larger, sigma'^2 = sigma^2 + h^2/4, so by the thin-ring
// formula U ~ ln(8R/sigma) - 1/2 (test_vortex_rings.cpp) the merged ring is slower by
// ln(sigma'/sigma) / (ln(8R/sigma) - 1/2) = 2.0e-3. The rest (radius R cos(pi/252), the coarser
// sum along the ring, the formula's O((sigma/R)^2) terms) measures 1.3e-4, so the slow-down must
// match the prediction to 5e-4; a merge that moved or weakened the ring by 0.1 % would fail.
TEST(WakeMerging, MergedRingTravelsAtTheSpeedOfTheRing) {
  const double R = 1.0, sigma = 0.1;
  const std::size_t n = 252;
  ParticleArrays a;
  add_ring(a, R, 1.0, sigma, n, 10.0, 0);
  for (std::size_t i = 0; i < a.size(); ++i) a.birth_time[i] = float(i);
  ParticleArrays m = a;
  ASSERT_EQ(merge_far_wake(m, unit_sphere()).after, n / 2);
  double travelled[2];
  for (int k = 0; k < 2; ++k) {
    auto e = make_particle_engine(Backend::cpu);
    e->append((k == 0 ? a : m).view());
    for (int s = 0; s < 50; ++s) e->step(0.01, 0.01 * s, {});
    ParticleArrays out;
    e->download(out);
    double z = 0.0;
    for (float v : out.z) z += v;
    travelled[k] = z / double(out.size()) - 10.0;
  }
  const double h = 2.0 * kPi * R / double(n);
  const double predicted =
      0.5 * std::log1p(h * h / (4.0 * sigma * sigma)) / (std::log(8.0 * R / sigma) - 0.5);
  const double slower = 1.0 - travelled[1] / travelled[0];
  std::printf(
      "[measured] ring travelled %.6f m, merged ring %.6f m: slower by %.3e (predicted %.3e)\n",
      travelled[0], travelled[1], slower, predicted);
  EXPECT_NEAR(slower, predicted, 5e-4);
}

}  // namespace
}  // namespace rw::particles::test
