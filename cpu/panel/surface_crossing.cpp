#include "cpu/panel/surface_crossing.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace rw::panel {
namespace {

// A blade's quick-reject shape: the segment from the root to the tip mid-chord points and the
// largest distance from it that a point of the surface has (plus the step's motion).
struct Capsule {
  Vec3 a, b;
  double radius = 0.0;
};

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / std::max(norm2(ab), 1e-300), 0.0, 1.0);
  return norm(p - (a + ab * t));
}

Capsule capsule_of(const SurfacePanels& s, double dt) {
  Capsule c;
  c.a = (s.node[s.idx(0, 0)] + s.node[s.idx(s.nc, 0)]) * 0.5;
  c.b = (s.node[s.idx(0, s.ns)] + s.node[s.idx(s.nc, s.ns)]) * 0.5;
  for (std::size_t k = 0; k < s.node.size(); ++k)
    c.radius =
        std::max(c.radius, distance_to_segment(s.node[k], c.a, c.b) + norm(s.node_vel[k]) * dt);
  return c;
}

}  // namespace

CrossingCounts push_out_crossings(const std::vector<SurfacePanels>& surfaces, double dt,
                                  const std::vector<Vec3>& before, particles::ParticleArrays& after,
                                  double clearance_chords) {
  if (before.size() != after.size())
    throw Error("push_out_crossings: the particles before and after the step differ in number");
  CrossingCounts counts;
  for (const SurfacePanels& s : surfaces) {
    const Capsule cap = capsule_of(s, dt);
    for (std::size_t k = 0; k < after.size(); ++k) {
      const Vec3 x0 = before[k];
      const Vec3 x1 = after.position(k);
      const double reach = cap.radius + norm(x1 - x0);
      if (distance_to_segment(x0, cap.a, cap.b) > reach) continue;
      ++counts.examined;
      for (int p = 0; p < s.panels(); ++p) {
        const Vec3& n = s.normal[p];
        const Vec3 c0 = s.colloc[p];
        const Vec3 c1 = c0 + s.body_vel[p] * dt;
        const double h0 = dot(n, x0 - c0), h1 = dot(n, x1 - c1);
        if ((h0 > 0.0) == (h1 > 0.0) || h0 == h1) continue;
        const double f = h0 / (h0 - h1);
        // The collocation point sits at three quarters of the panel's chord: the panel spans
        // [-3/4, 1/4] dc about it chordwise (tau_c points to the trailing edge) and +-ds/2
        // spanwise.
        const Vec3 y = (x0 + (x1 - x0) * f) - (c0 + (c1 - c0) * f);
        const double xi = dot(y, s.tau_c[p]), eta = dot(y, s.tau_s[p]);
        if (xi < -0.75 * s.dc[p] || xi > 0.25 * s.dc[p] || std::abs(eta) > 0.5 * s.ds[p]) continue;
        const double side = h0 > 0.0 ? 1.0 : -1.0;
        const Vec3 moved = x1 + n * (side * clearance_chords * s.dc[p] - h1);
        after.x[k] = static_cast<float>(moved.x);
        after.y[k] = static_cast<float>(moved.y);
        after.z[k] = static_cast<float>(moved.z);
        ++counts.moved;
        break;
      }
    }
  }
  return counts;
}

}  // namespace rw::panel
