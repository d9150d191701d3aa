// The blade lattice's field on the particles through segment clusters against the exact sum over
// every segment (the OpenMP panel kernels' two paths).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "cpu/panel/panel_kernels.hpp"
#include "tests/relative_rms.hpp"

namespace rw::panel {
namespace {

// Four rectangular blades of 30 x 10 vortex rings, 2 m long, 0.12 m chord, at 90 deg to each
// other, circulations of a smooth spanwise loading with noise on top; cores 5 mm.
SegmentSet rotor_lattice(std::mt19937& rng) {
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  SegmentSet s;
  for (int b = 0; b < 4; ++b) {
    const double psi = 0.5 * std::numbers::pi * b;
    const Vec3 span{std::cos(psi), std::sin(psi), 0.0}, chord{std::sin(psi), -std::cos(psi), 0.0};
    const auto at = [&](int i, int j) {
      return (0.44 + 1.56 * j / 30.0) * span + 0.012 * i * chord;
    };
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 10; ++i) {
        const double gamma = 3.0 * std::sin(std::numbers::pi * (j + 0.5) / 30.0) + noise(rng);
        s.add_ring(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j), gamma, 0.005);
      }
  }
  return s;
}

struct Field {
  std::vector<float> f[12];  // u v w, grad 9
  explicit Field(std::size_t n) {
    for (auto& v : f) v.assign(n, 0.0f);
  }
  particles::MutableVelocityView view() {
    particles::MutableVelocityView o{f[0].data(), f[1].data(), f[2].data()};
    for (int k = 0; k < 9; ++k) o.grad[k] = f[3 + k].data();
    o.count = f[0].size();
    return o;
  }
};

// Particles in a slab round the rotor disc (within 0.5 m of its plane), cores 2 to 20 cm.
particles::ParticleArrays particles_round_the_disc(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> xy(-2.4, 2.4), z(-0.5, 0.5), core(0.02, 0.2);
  particles::ParticleArrays a;
  for (std::size_t i = 0; i < n; ++i)
    a.push_back({xy(rng), xy(rng), z(rng)}, {}, core(rng), 0, 0.0);
  return a;
}

struct Errors {
  double velocity, gradient;
};

Errors clustered_against_exact(double theta) {
  std::mt19937 rng(4);
  const SegmentSet lattice = rotor_lattice(rng);
  const particles::ParticleArrays a = particles_round_the_disc(rng, 6000);
  const auto exact = make_cpu_panel_kernels();
  const auto clustered = make_cpu_panel_kernels();
  clustered->set_far_field_theta(theta);
  exact->set_field_segments(lattice);
  clustered->set_field_segments(lattice);
  Field e(a.size()), c(a.size());
  exact->add_field_at_particles(a.view(), e.view(), true, nullptr);
  clustered->add_field_at_particles(a.view(), c.view(), true, nullptr);
  return {rw::test::relative_rms(c, e, 0, 3), rw::test::relative_rms(c, e, 3, 12)};
}

// With a tiny opening angle every cluster is near: the clustered path sums every segment exactly,
// in another order, so it gives the exact one to the float outputs' rounding.
TEST(SegmentClusters, TinyOpeningAngleIsTheExactSum) {
  const Errors e = clustered_against_exact(1e-4);
  EXPECT_LT(e.velocity, 1e-6);
  EXPECT_LT(e.gradient, 1e-6);
}

// At the tree's default opening angle the clustered field is within 5e-3 RMS of the exact one in
// velocity and gradient, and halving the angle cuts the error at least threefold (second order:
// fourfold). Measured: see the output.
TEST(SegmentClusters, ErrorFallsWithTheOpeningAngle) {
  const Errors coarse = clustered_against_exact(0.35);
  const Errors fine = clustered_against_exact(0.175);
  std::printf(
      "[measured] segment clusters: theta 0.35 velocity %.2e gradient %.2e; "
      "0.175: %.2e %.2e\n",
      coarse.velocity, coarse.gradient, fine.velocity, fine.gradient);
  EXPECT_LT(coarse.velocity, 5e-3);
  EXPECT_LT(coarse.gradient, 5e-3);
  EXPECT_GT(coarse.velocity / fine.velocity, 3.0);
  EXPECT_GT(coarse.gradient / fine.gradient, 3.0);
}

}  // namespace
}  // namespace rw::panel
