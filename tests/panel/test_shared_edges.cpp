// Shared lattice edges merged into net segments: the same field from half the segments.
#include <gtest/gtest.h>

#include <random>

#include "common/panel_segment_field.hpp"
#include "cpu/panel/panel_kernels.hpp"

namespace rw::panel {
namespace {

// A 4 x 3 lattice of rings with random strengths and a common core: 48 ring segments, of which
// the 17 inner edges are shared by two rings, leave 31 net segments; velocity and gradient at
// random points (some inside the cores) agree with the unmerged set to round-off (1e-12 of the
// largest value: the sums only change order).
TEST(SharedEdges, LatticeKeepsItsFieldWithFewerSegments) {
  constexpr int nc = 4, ns = 3;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> node((nc + 1) * (ns + 1));
  for (int j = 0; j <= ns; ++j)
    for (int i = 0; i <= nc; ++i)
      node[j * (nc + 1) + i] = Vec3{0.1 * i, 0.3 * j, 0.02 * i * i + 0.01 * u(rng)};
  SegmentSet rings;
  for (int j = 0; j < ns; ++j)
    for (int i = 0; i < nc; ++i) {
      const auto n = [&](int a, int b) { return node[(j + b) * (nc + 1) + i + a]; };
      rings.add_ring(n(0, 0), n(1, 0), n(1, 1), n(0, 1), u(rng), 0.05);
    }
  const SegmentSet net = merge_shared_edges(rings);
  EXPECT_EQ(rings.size(), 48);
  EXPECT_EQ(net.size(), 48 - 17);
  for (int k = 0; k < 50; ++k) {
    const Vec3 p{0.5 * u(rng) + 0.2, 0.6 * u(rng) + 0.45, 0.1 * u(rng)};
    double g0[9], g1[9];
    const Vec3 v0 = segments_velocity_gradient_at(rings.view(), p, 0.0, g0);
    const Vec3 v1 = segments_velocity_gradient_at(net.view(), p, 0.0, g1);
    double scale = norm(v0);
    for (double g : g0) scale = std::max(scale, std::abs(g));
    EXPECT_NEAR(norm(v1 - v0), 0.0, 1e-12 * scale) << k;
    for (int m = 0; m < 9; ++m) EXPECT_NEAR(g1[m], g0[m], 1e-12 * scale) << k << " " << m;
  }
}

// Edges of different cores stay apart (the field would change); equal and opposite ones vanish.
TEST(SharedEdges, DifferentCoresStayAndCancellingEdgesGo) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0}, d{0, 1, 0};
  SegmentSet s;
  s.add_ring(a, b, c, d, 2.0, 0.1);
  s.add_ring(a, d, c, b, 2.0, 0.1);  // the same ring reversed: cancels it
  EXPECT_EQ(merge_shared_edges(s).size(), 0);
  SegmentSet t;
  t.add(a, b, 1.0, 0.1);
  t.add(b, a, 1.0, 0.2);
  EXPECT_EQ(merge_shared_edges(t).size(), 2);
  SegmentSet w;
  w.add(a, b, 1.0, 0.1);
  w.add(b, a, 0.25, 0.1);
  const SegmentSet m = merge_shared_edges(w);
  ASSERT_EQ(m.size(), 1);
  EXPECT_DOUBLE_EQ(m.view().gamma[0] * (m.view().bx[0] - m.view().ax[0]), 0.75);
}

}  // namespace
}  // namespace rw::panel
