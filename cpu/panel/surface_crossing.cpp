#include "cpu/panel/surface_crossing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace rw::panel {
namespace {

// A blade's quick-reject shape: the segment from the root to the tip mid-chord points and the
// largest distance from it that a point of the surface has (plus the step's motion); and, per
// spanwise strip, the interval of distances along that segment that the strip covers over the
// step. A crossing point lies on the particle's path and on the moving panel, so its distance
// along the segment lies in both the path's and the strip's interval: only strips whose interval
// meets the path's need their panels tested (one or two of 30 on the HART II mesh).
struct Capsule {
  Vec3 a, b, axis;
  double radius = 0.0;
  std::vector<double> lo, hi;  // per strip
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
  c.axis = (c.b - c.a) / std::max(norm(c.b - c.a), 1e-300);
  for (std::size_t k = 0; k < s.node.size(); ++k)
    c.radius =
        std::max(c.radius, distance_to_segment(s.node[k], c.a, c.b) + norm(s.node_vel[k]) * dt);
  c.lo.assign(s.ns, std::numeric_limits<double>::infinity());
  c.hi.assign(s.ns, -std::numeric_limits<double>::infinity());
  for (int j = 0; j < s.ns; ++j)
    for (int jj = j; jj <= j + 1; ++jj)
      for (int i = 0; i <= s.nc; ++i) {
        const int k = s.idx(i, jj);
        for (const Vec3& x : {s.node[k], s.node[k] + s.node_vel[k] * dt}) {
          const double d = dot(x - c.a, c.axis);
          c.lo[j] = std::min(c.lo[j], d);
          c.hi[j] = std::max(c.hi[j], d);
        }
      }
  return c;
}

// Puts particle k back off panel p of s if its path crosses it; true when it did.
bool push_off_panel(const SurfacePanels& s, int p, double dt, const Vec3& x0,
                    particles::ParticleArrays& after, std::size_t k, double clearance_chords) {
  const Vec3 x1 = after.position(k);
  const Vec3& n = s.normal[p];
  const Vec3 c0 = s.colloc[p];
  const Vec3 c1 = c0 + s.body_vel[p] * dt;
  const double h0 = dot(n, x0 - c0), h1 = dot(n, x1 - c1);
  if ((h0 > 0.0) == (h1 > 0.0) || h0 == h1) return false;
  const double f = h0 / (h0 - h1);
  // The collocation point sits at three quarters of the panel's chord: the panel spans
  // [-3/4, 1/4] dc about it chordwise (tau_c points to the trailing edge) and +-ds/2 spanwise.
  const Vec3 y = (x0 + (x1 - x0) * f) - (c0 + (c1 - c0) * f);
  const double xi = dot(y, s.tau_c[p]), eta = dot(y, s.tau_s[p]);
  if (xi < -0.75 * s.dc[p] || xi > 0.25 * s.dc[p] || std::abs(eta) > 0.5 * s.ds[p]) return false;
  const double side = h0 > 0.0 ? 1.0 : -1.0;
  const Vec3 moved = x1 + n * (side * clearance_chords * s.dc[p] - h1);
  after.x[k] = static_cast<float>(moved.x);
  after.y[k] = static_cast<float>(moved.y);
  after.z[k] = static_cast<float>(moved.z);
  return true;
}

}  // namespace

CrossingCounts push_out_crossings(const std::vector<SurfacePanels>& surfaces, double dt,
                                  const std::vector<Vec3>& before, particles::ParticleArrays& after,
                                  double clearance_chords) {
  if (before.size() != after.size())
    throw Error("push_out_crossings: the particles before and after the step differ in number");
  std::vector<Capsule> caps;
  for (const SurfacePanels& s : surfaces) caps.push_back(capsule_of(s, dt));
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(after.size());
  if (after.size() > std::numeric_limits<std::uint32_t>::max())
    throw Error("push_out_crossings: more particles than 32-bit indices address");
  std::size_t examined = 0;
  std::vector<std::uint8_t> moved(after.size(), 0);
  // Particles are independent; each meets the blades in order, as it would one after another.
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : examined)
  for (std::ptrdiff_t kk = 0; kk < n; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const Vec3 x0 = before[k];
    for (std::size_t b = 0; b < surfaces.size(); ++b) {
      const SurfacePanels& s = surfaces[b];
      const Capsule& cap = caps[b];
      const Vec3 x1 = after.position(k);
      const double reach = cap.radius + norm(x1 - x0);
      if (distance_to_segment(x0, cap.a, cap.b) > reach) continue;
      ++examined;
      const double d0 = dot(x0 - cap.a, cap.axis), d1 = dot(x1 - cap.a, cap.axis);
      const double dmin = std::min(d0, d1), dmax = std::max(d0, d1);
      bool done = false;
      for (int j = 0; j < s.ns && !done; ++j) {
        if (cap.hi[j] < dmin || cap.lo[j] > dmax) continue;
        for (int i = 0; i < s.nc && !done; ++i)
          done = push_off_panel(s, j * s.nc + i, dt, x0, after, k, clearance_chords);
      }
      if (done) moved[k] = 1;
    }
  }
  CrossingCounts c;
  c.examined = examined;
  for (std::size_t k = 0; k < moved.size(); ++k)
    if (moved[k]) c.moved_index.push_back(static_cast<std::uint32_t>(k));
  c.moved = c.moved_index.size();
  return c;
}

}  // namespace rw::panel
