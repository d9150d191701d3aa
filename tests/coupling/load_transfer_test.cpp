#include "cpu/coupling/load_transfer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/error.hpp"

namespace rw::coupling {
namespace {

std::vector<double> random_edges(std::mt19937& rng, double a, double b, int n) {
  std::uniform_real_distribution<double> u(a, b);
  std::vector<double> e{a, b};
  for (int i = 0; i < n - 1; ++i) e.push_back(u(rng));
  std::sort(e.begin(), e.end());
  return e;
}

// Force and moment about the axis must be the same on both sides to rounding (relative 1e-12):
// the transfer is exact by construction, not only in the limit of fine meshes.
TEST(LoadTransfer, PreservesForceAndMomentExactlyOnUnrelatedMeshes) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 100.0);
  for (int trial = 0; trial < 20; ++trial) {
    SpanLoads aero;
    aero.edges = random_edges(rng, 0.45, 2.0, 30);
    for (std::size_t i = 0; i + 1 < aero.edges.size(); ++i) {
      aero.force.push_back({n(rng), n(rng), n(rng)});
      aero.moment.push_back({n(rng), n(rng), n(rng)});
    }
    const auto beam = transfer_loads(aero, random_edges(rng, 0.44, 2.0, 7 + trial));
    const Resultant a = resultant(aero), b = resultant(beam);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(a.force[c], b.force[c], 1e-12 * (1 + std::abs(a.force[c])));
      EXPECT_NEAR(a.moment[c], b.moment[c], 1e-11 * (1 + std::abs(a.moment[c])));
    }
  }
}

TEST(LoadTransfer, IdenticalMeshesCopyTheLoads) {
  SpanLoads aero{{0.5, 1.0, 2.0}, {{1, 2, 3}, {4, 5, 6}}, {{0.1, 0.2, 0.3}, {0, 0, 0}}};
  const auto beam = transfer_loads(aero, aero.edges);
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(beam.force[i][c], aero.force[i][c]);
      EXPECT_NEAR(beam.moment[i][c], aero.moment[i][c], 1e-15);
    }
}

TEST(LoadTransfer, LiftingSurfaceBeyondTheBeamIsAnError) {
  SpanLoads aero{{0.2, 2.0}, {{0, 0, 1}}, {{0, 0, 0}}};
  EXPECT_THROW(transfer_loads(aero, {0.44, 2.0}), Error);
}

}  // namespace
}  // namespace rw::coupling
