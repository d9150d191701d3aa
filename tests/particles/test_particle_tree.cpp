// The tree code against the sums it replaces: its cluster expansion against the singular sum of
// the cluster, and its whole result against the all-pairs loops, in every mode.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/particle_engine.hpp"
#include "common/vortex_multipole.hpp"
#include "cpu/particles/pair_interactions.hpp"
#include "cpu/particles/particle_tree.hpp"
#include "tests/particles/particle_clouds.hpp"
#include "tests/relative_rms.hpp"

namespace rw::particles {
namespace {

struct Cluster {
  std::vector<Vec3> x, alpha;
  Vec3 centre;
};

Cluster random_cluster(std::mt19937& rng, double radius, int n) {
  Cluster c;
  c.centre = {0.3, -0.2, 0.1};
  for (int i = 0; i < n; ++i) {
    Vec3 d = test::random_point(rng, radius);
    c.x.push_back(c.centre + d);
    c.alpha.push_back(test::random_point(rng, 1e-2));
  }
  return c;
}

Vec3 velocity(const Vec3& R, const ClusterMoments<double>& m) {
  double g1, g2, g3;
  wl_radial_terms(dot(R, R), 0.0, g1, g2, g3);
  return multipole_velocity(R, m.A, m.M[0], m.M[1], m.M[2], g1, g2);
}

ClusterMoments<double> moments_of(const Cluster& c) {
  ClusterMoments<double> m;
  for (std::size_t i = 0; i < c.x.size(); ++i) add_to_moments(c.x[i] - c.centre, c.alpha[i], m);
  return m;
}

// u = -(1/4pi) sum r x alpha / |r|^3, the singular sum the expansion approximates.
Vec3 singular_velocity(const Cluster& c, const Vec3& x) {
  Vec3 u{};
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    const Vec3 r = x - c.x[i];
    u += cross(r, c.alpha[i]) * (-kInvFourPi / std::pow(dot(r, r), 1.5));
  }
  return u;
}

// The first neglected term is O((s / D)^2) of the monopole's scale: the error at a distance D from
// a cluster of radius s falls as D^-4 (velocity ~ D^-2 times (s / D)^2). Doubling D from 8 s to
// 16 s and 32 s must cut it by close to 16; the bound, 11, is an order of 3.5, which a monopole
// alone (order 3) fails.
TEST(VortexMultipole, DipoleErrorFallsAsTheFourthPowerOfDistance) {
  std::mt19937 rng(7);
  const double s = 0.05;
  const Cluster c = random_cluster(rng, s, 40);
  const ClusterMoments<double> m = moments_of(c);
  const Vec3 dir = Vec3{0.48, -0.6, 0.64} / norm(Vec3{0.48, -0.6, 0.64});
  double previous = 0.0;
  for (const double D : {8 * s, 16 * s, 32 * s}) {
    const Vec3 x = c.centre + D * dir;
    const double err = norm(velocity(x - c.centre, m) - singular_velocity(c, x));
    const double scale = norm(singular_velocity(c, x));
    EXPECT_LT(err, 0.02 * scale) << "D = " << D;
    if (previous > 0.0) {
      EXPECT_GT(previous / err, 11.0) << "D = " << D;
    }
    previous = err;
  }
}

// The gradient is that of the velocity (central differences, h = 1e-5 of the distance, error
// ~h^2) and traceless: the far field has no divergence.
TEST(VortexMultipole, GradientIsTheVelocitysDerivative) {
  std::mt19937 rng(11);
  const Cluster c = random_cluster(rng, 0.1, 30);
  const ClusterMoments<double> m = moments_of(c);
  const Vec3 R{0.7, 0.4, -0.5};
  double g1, g2, g3;
  wl_radial_terms(dot(R, R), 0.0, g1, g2, g3);
  const Jacobian3T<double> J =
      multipole_velocity_gradient(R, m.A, m.M[0], m.M[1], m.M[2], g1, g2, g3);
  const double g[9] = {J.x.x, J.x.y, J.x.z, J.y.x, J.y.y, J.y.z, J.z.x, J.z.y, J.z.z};
  const double h = 1e-5;
  double largest = 0.0;
  for (int q = 0; q < 9; ++q) largest = std::max(largest, std::abs(g[q]));
  for (int j = 0; j < 3; ++j) {
    Vec3 e{};
    e[j] = h;
    const Vec3 du = (velocity(R + e, m) - velocity(R - e, m)) / (2.0 * h);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(g[3 * i + j], du[i], 1e-7 * largest) << i << j;
  }
  EXPECT_NEAR(g[0] + g[4] + g[8], 0.0, 1e-12 * largest);
}

// The regularised radial terms are the kernel's own: g1 = -f and g2 = 3 fp of wl_factors, the
// functions the pair loops use, and each is 2 d/d|R|^2 of the one before (central differences in
// |R|^2, h = 1e-6 of it).
TEST(VortexMultipole, WinckelmansLeonardTermsAreTheKernelsOwn) {
  for (const double s2 : {0.01, 0.1, 1.0})
    for (const double r2 : {0.05, 0.5, 4.0}) {
      double g1, g2, g3, f, fp;
      wl_radial_terms(r2, s2, g1, g2, g3);
      wl_factors(r2, s2, f, fp);
      EXPECT_NEAR(g1, -f, 1e-12 * std::abs(f));
      EXPECT_NEAR(g2, 3.0 * fp, 1e-12 * std::abs(fp));
      const double h = 1e-6 * r2;
      double a1, a2, a3, b1, b2, b3;
      wl_radial_terms(r2 + h, s2, a1, a2, a3);
      wl_radial_terms(r2 - h, s2, b1, b2, b3);
      EXPECT_NEAR(g2, (a1 - b1) / h, 1e-6 * std::abs(g2));
      EXPECT_NEAR(g3, (a2 - b2) / h, 1e-6 * std::abs(g3));
    }
}

// A wake-like cloud: a stack of 40 vortex rings of 500 particles (cores overlapping along each
// ring), 2 cm apart, with random strengths on top so that no symmetry hides an error.
ParticleArrays ring_stack(std::mt19937& rng, int rings = 40, int per_ring = 500) {
  ParticleArrays a;
  for (int k = 0; k < rings; ++k)
    test::add_ring(a, 1.0 - 0.005 * k, 0.5, 0.03, std::size_t(per_ring), 0.02 * k - 0.4, k);
  std::uniform_real_distribution<float> u(-2e-4f, 2e-4f);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a.alpha_x[i] += u(rng);
    a.alpha_y[i] += u(rng);
    a.alpha_z[i] += u(rng);
  }
  return a;
}

struct Result {
  std::vector<float> f[15];  // u v w, dalpha x y z, grad 9
  explicit Result(std::size_t n) {
    for (auto& v : f) v.assign(n, 0.0f);
  }
  cpu::PairOutputs outputs(cpu::PairMode mode) {
    cpu::PairOutputs o{f[0].data(), f[1].data(), f[2].data()};
    if (mode == cpu::PairMode::transposed || mode == cpu::PairMode::classical) {
      o.dalpha_x = f[3].data();
      o.dalpha_y = f[4].data();
      o.dalpha_z = f[5].data();
    } else if (mode == cpu::PairMode::gradient) {
      for (int q = 0; q < 9; ++q) o.grad[q] = f[6 + q].data();
    }
    return o;
  }
};

struct Comparison {
  double velocity, second;  // relative RMS errors: velocity, and stretching or gradient
};

Comparison tree_against_direct(const ParticleArrays& a, cpu::PairMode mode, double theta,
                               Kernel kernel = Kernel::winckelmans_leonard) {
  const cpu::SourceArrays s{a.x.data(),       a.y.data(),       a.z.data(),     a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), a.sigma.data(), a.size()};
  const cpu::TargetArrays t{a.x.data(),       a.y.data(),       a.z.data(), a.alpha_x.data(),
                            a.alpha_y.data(), a.alpha_z.data(), a.size()};
  Result direct(a.size()), tree(a.size());
  cpu::pair_interactions(kernel, mode, s, t, direct.outputs(mode));
  cpu::tree_interactions(kernel, mode, s, t, tree.outputs(mode), {theta, 64});
  const int second_last = mode == cpu::PairMode::gradient ? 15 : 6;
  const int second_first = mode == cpu::PairMode::gradient ? 6 : 3;
  return {rw::test::relative_rms(tree, direct, 0, 3),
          mode == cpu::PairMode::velocity
              ? 0.0
              : rw::test::relative_rms(tree, direct, second_first, second_last)};
}

// With an opening angle near zero no node is far: every pair is summed directly, only in another
// order (the Morton order of the gathered leaves), so the tree must give the all-pairs result to
// FP32 rounding. This checks the sorting, gathering and scattering back.
TEST(ParticleTree, TinyOpeningAngleIsTheDirectSum) {
  std::mt19937 rng(3);
  const ParticleArrays a = test::random_cloud(rng, 6000, 0.02, 0.05);
  for (const cpu::PairMode mode : {cpu::PairMode::velocity, cpu::PairMode::transposed,
                                   cpu::PairMode::classical, cpu::PairMode::gradient}) {
    const Comparison e = tree_against_direct(a, mode, 1e-4);
    EXPECT_LT(e.velocity, 1e-5) << int(mode);
    EXPECT_LT(e.second, 1e-5) << int(mode);
  }
}

// The Gaussian kernel's far field is the singular expansion, taken only where every core is small
// against the distance: on a stack of 20 rings of 300 at theta 0.35 its error is that of the
// expansion, below 1.5e-2 RMS (measured 2.8e-3 velocity, 4.9e-3 stretching). The Gaussian pair
// loop is the slow one, hence the smaller stack.
TEST(ParticleTree, GaussianKernelFarFieldIsTheSingularOne) {
  std::mt19937 rng(6);
  const ParticleArrays a = ring_stack(rng, 20, 300);
  const Comparison e = tree_against_direct(a, cpu::PairMode::transposed, 0.35, Kernel::gaussian);
  std::printf("[measured] gaussian kernel, theta 0.35: velocity %.2e, stretching %.2e\n",
              e.velocity, e.second);
  EXPECT_LT(e.velocity, 1.5e-2);
  EXPECT_LT(e.second, 1.5e-2);
}

// The error is set by the opening angle: halving theta cuts it at least threefold (second order:
// fourfold), in velocity and in stretching or gradient alike, and at theta 0.25 it is below 5e-3
// of the field (RMS). Measured on this stack of rings, a harder case than a rotor wake (its
// particles are as dense and coherent as a wake's near sheet everywhere): velocity 1.8e-2 at 0.5,
// 3.3e-3 at 0.25 (the HART II wake, perf/README.md: 5.0e-3 and 1.0e-3).
TEST(ParticleTree, ErrorFallsWithTheOpeningAngle) {
  std::mt19937 rng(5);
  const ParticleArrays a = ring_stack(rng);
  for (const cpu::PairMode mode : {cpu::PairMode::transposed, cpu::PairMode::gradient}) {
    const Comparison coarse = tree_against_direct(a, mode, 0.5);
    const Comparison fine = tree_against_direct(a, mode, 0.25);
    std::printf("mode %d: theta 0.5 velocity %.2e second %.2e; theta 0.25 %.2e %.2e\n", int(mode),
                coarse.velocity, coarse.second, fine.velocity, fine.second);
    EXPECT_LT(fine.velocity, 5e-3);
    EXPECT_LT(fine.second, 5e-3);
    EXPECT_GT(coarse.velocity / fine.velocity, 3.0);
    EXPECT_GT(coarse.second / fine.second, 3.0);
  }
}

// The CPU engine on the tree code follows the one summing all pairs: the right-hand side of the
// particles (velocity with the free stream, stretching) and the velocity at other points, within
// 1.5e-2 RMS at the default opening angle 0.35. Measured on the ring stack: 7.7e-3 velocity,
// 6.4e-3 stretching, 2.5e-3 at points around it; 2.3e-3 on the HART II wake (perf/README.md).
TEST(ParticleTree, EngineOnTheTreeFollowsTheDirectOne) {
  std::mt19937 rng(9);
  ParticleArrays a = ring_stack(rng);
  ParticleOptions direct_options, tree_options;
  tree_options.summation = Summation::tree;
  const auto direct = make_particle_engine(Backend::cpu, direct_options);
  const auto tree = make_particle_engine(Backend::cpu, tree_options);
  direct->append(a.view());
  tree->append(a.view());
  const Vec3 free_stream{1.0, 0.0, -0.5};
  std::vector<Vec3f> ud, dad, ut, dat;
  direct->evaluate_rhs(0.0, free_stream, ud, dad);
  tree->evaluate_rhs(0.0, free_stream, ut, dat);
  std::vector<Vec3> points;
  for (int i = 0; i < 5000; ++i) points.push_back(test::random_point(rng, 1.2));
  std::vector<Vec3> pd(points.size()), pt(points.size());
  direct->induced_velocity(points, pd);
  tree->induced_velocity(points, pt);
  const auto rms = [](const auto& x, const auto& ref, Vec3 offset) {
    double d = 0.0, s = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Vec3 r = Vec3(ref[i]) - offset;
      d += dot(Vec3(x[i]) - Vec3(ref[i]), Vec3(x[i]) - Vec3(ref[i]));
      s += dot(r, r);
    }
    return std::sqrt(d / s);
  };
  const double eu = rms(ut, ud, free_stream), ea = rms(dat, dad, Vec3{});
  const double ep = rms(pt, pd, Vec3{});
  std::printf("[measured] tree engine, theta 0.35: velocity %.2e, stretching %.2e, points %.2e\n",
              eu, ea, ep);
  EXPECT_LT(eu, 1.5e-2);
  EXPECT_LT(ea, 1.5e-2);
  EXPECT_LT(ep, 1.5e-2);
}

}  // namespace
}  // namespace rw::particles
