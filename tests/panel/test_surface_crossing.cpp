// Particles crossing a lifting surface during a step are put back on their side
// (cpu/panel/surface_crossing.hpp), on a flat 1 m x 1 m plate of 4 x 4 panels in the plane z = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cpu/panel/surface_crossing.hpp"

namespace rw::panel {
namespace {

constexpr int kN = 4;
constexpr double kDt = 0.02;

// Chordwise along x (leading edge x = 0), spanwise along y; all nodes move with `velocity`.
std::vector<SurfacePanels> plate(const Vec3& velocity) {
  std::vector<Vec3> nodes, vel;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      nodes.push_back({double(i) / kN, double(j) / kN, 0.0});
      vel.push_back(velocity);
    }
  std::vector<SurfacePanels> s(1);
  build_surface_panels(nodes, vel, kN, kN, 1, s[0]);
  return s;
}

struct Moved {
  Vec3 end;
  CrossingCounts counts;
};
Moved step_particle(const std::vector<SurfacePanels>& s, const Vec3& from, const Vec3& to) {
  particles::ParticleArrays after;
  after.push_back(to, {0.0, 0.0, 1e-3}, 0.05);
  const CrossingCounts c = push_out_crossings(s, kDt, {from}, after, 0.5);
  return {after.position(0), c};
}

// FP32 positions: 1e-6 m.
constexpr double kTol = 1e-6;

TEST(SurfaceCrossing, ParticleThroughThePlateGoesBackToItsSide) {
  const auto s = plate({});
  const double side = s[0].normal[0].z > 0 ? 1.0 : -1.0;  // the plate's normal is +-z
  const Moved m = step_particle(s, {0.4, 0.6, 0.01 * side}, {0.42, 0.6, -0.01 * side});
  EXPECT_EQ(m.counts.moved, 1u);
  // Half a panel chord (0.125 m) off the plate, on the side it came from; x and y unchanged.
  EXPECT_NEAR(m.end.z, 0.125 * side, kTol);
  EXPECT_NEAR(m.end.x, 0.42, kTol);
  EXPECT_NEAR(m.end.y, 0.6, kTol);
}

TEST(SurfaceCrossing, ParticleNearTheLeadingEdgeIsCaughtOneBesideThePlateIsNot) {
  const auto s = plate({});
  EXPECT_EQ(step_particle(s, {0.01, 0.3, 0.01}, {0.01, 0.3, -0.01}).counts.moved, 1u);
  EXPECT_EQ(step_particle(s, {-0.01, 0.3, 0.01}, {-0.01, 0.3, -0.01}).counts.moved, 0u);
  EXPECT_EQ(step_particle(s, {0.5, 1.02, 0.01}, {0.5, 1.02, -0.01}).counts.moved, 0u);
}

TEST(SurfaceCrossing, ParticleThatStaysOnOneSideIsLeftAlone) {
  const auto s = plate({});
  const Moved m = step_particle(s, {0.5, 0.5, 0.02}, {0.5, 0.5, 0.001});
  EXPECT_EQ(m.counts.moved, 0u);
  EXPECT_NEAR(m.end.z, 0.001, kTol);
  EXPECT_EQ(m.counts.examined, 1u);
  // Far from the blade: not even examined panel by panel.
  EXPECT_EQ(step_particle(s, {5.0, 5.0, 0.01}, {5.0, 5.0, -0.01}).counts.examined, 0u);
}

TEST(SurfaceCrossing, PlateSweptThroughAStillParticleIsCaught) {
  // The plate rises 2 cm in the step through a particle 1 cm above it: the particle ends up on
  // the plate's upper side again, half a panel chord above the plate's new position.
  const auto s = plate({0.0, 0.0, 1.0});
  const Moved m = step_particle(s, {0.5, 0.5, 0.01}, {0.5, 0.5, 0.01});
  EXPECT_EQ(m.counts.moved, 1u);
  EXPECT_NEAR(m.end.z, 0.02 + 0.125, kTol);
}

}  // namespace
}  // namespace rw::panel
