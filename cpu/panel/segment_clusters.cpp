#include "cpu/panel/segment_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cpu/panel/segment_sums.hpp"
#include "cpu/particles/far_nodes.hpp"
#include "cpu/particles/morton_order.hpp"

namespace rw::panel {
namespace {

constexpr int kClusterSegments = 32;
constexpr std::size_t kGroup = 32;  // particles per traversal

// One thread's gathered near segments and far clusters for a group of particles.
struct Workspace {
  SegmentSet near;
  particles::cpu::FarNodes far;
};

}  // namespace

SegmentClusters::SegmentClusters(const SegmentSet& segments) {
  const SegmentArrays s = segments.view();
  const auto n = std::size_t(s.count);
  if (n == 0) return;
  std::vector<float> mx(n), my(n), mz(n);
  for (std::size_t k = 0; k < n; ++k) {
    mx[k] = float(0.5 * (s.ax[k] + s.bx[k]));
    my[k] = float(0.5 * (s.ay[k] + s.by[k]));
    mz[k] = float(0.5 * (s.az[k] + s.bz[k]));
  }
  std::vector<std::uint64_t> keys;
  const std::vector<std::uint32_t> order =
      particles::cpu::morton_order(mx.data(), my.data(), mz.data(), n, keys);
  for (const std::uint32_t k : order)
    m_sorted.add({s.ax[k], s.ay[k], s.az[k]}, {s.bx[k], s.by[k], s.bz[k]}, s.gamma[k], s.core[k]);

  const SegmentArrays q = m_sorted.view();
  for (int b = 0; b < q.count; b += kClusterSegments) {
    Cluster c;
    c.begin = b;
    c.end = std::min(q.count, b + kClusterSegments);
    // Centre: the midpoints weighted by |Gamma| |b - a| (the mean where all vanish).
    Vec3 centre{}, mean{};
    double weight = 0.0;
    for (int k = c.begin; k < c.end; ++k) {
      const Vec3 a{q.ax[k], q.ay[k], q.az[k]}, e{q.bx[k], q.by[k], q.bz[k]};
      const double w = std::abs(q.gamma[k]) * norm(e - a);
      centre += w * (0.5 * (a + e));
      mean += 0.5 * (a + e);
      weight += w;
    }
    c.centre = weight > 0.0 ? centre / weight : mean / double(c.end - c.begin);
    particles::ClusterMoments<float> m;
    for (int k = c.begin; k < c.end; ++k) {
      const Vec3 a{q.ax[k], q.ay[k], q.az[k]}, e{q.bx[k], q.by[k], q.bz[k]};
      add_to_moments(Vec3f(0.5 * (a + e) - c.centre), Vec3f(q.gamma[k] * (e - a)), m);
      c.radius = std::max({c.radius, norm(a - c.centre), norm(e - c.centre)});
      c.core_max = std::max(c.core_max, q.core[k]);
    }
    m_clusters.push_back(c);
    m_moments.push_back(m);
  }
}

void SegmentClusters::add_field(const particles::ParticleArraysView& p,
                                const particles::MutableVelocityView& out, bool want_gradient,
                                double theta) const {
  if (p.count == 0 || m_clusters.empty()) return;
  std::vector<std::uint64_t> keys;
  const std::vector<std::uint32_t> order =
      particles::cpu::morton_order(p.x, p.y, p.z, p.count, keys);
  const SegmentArrays all = m_sorted.view();
  const std::ptrdiff_t groups = std::ptrdiff_t((p.count + kGroup - 1) / kGroup);
#pragma omp parallel
  {
    Workspace ws;
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t gi = 0; gi < groups; ++gi) {
      const std::size_t b = std::size_t(gi) * kGroup;
      const std::size_t m = std::min(kGroup, p.count - b);
      Vec3 centre{};
      double core_max = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = order[b + k];
        centre += Vec3{p.x[i], p.y[i], p.z[i]};
        if (p.sigma) core_max = std::max(core_max, double(p.sigma[i]));
      }
      centre = centre / double(m);
      double radius = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = order[b + k];
        radius = std::max(radius, norm(Vec3{p.x[i], p.y[i], p.z[i]} - centre));
      }

      ws.near.clear();
      ws.far.clear();
      for (std::size_t c = 0; c < m_clusters.size(); ++c) {
        const Cluster& cl = m_clusters[c];
        const double d = norm(cl.centre - centre) - radius;
        if (d > 0.0 && cl.radius <= theta * d && std::max(cl.core_max, core_max) <= theta * d) {
          ws.far.add(Vec3f(cl.centre), m_moments[c], 0.0f);
        } else {
          for (int k = cl.begin; k < cl.end; ++k)
            ws.near.add({all.ax[k], all.ay[k], all.az[k]}, {all.bx[k], all.by[k], all.bz[k]},
                        all.gamma[k], all.core[k]);
        }
      }

      const SegmentArrays near = ws.near.view();
      for (std::size_t k = 0; k < m; ++k) {
        const std::uint32_t i = order[b + k];
        const Vec3 x{p.x[i], p.y[i], p.z[i]};
        double r[12] = {};
        if (near.count > 0)
          cpu::segment_sums(near, x, p.sigma ? p.sigma[i] : 0.0, want_gradient, r);
        const auto xf = float(x.x), yf = float(x.y), zf = float(x.z);
        const Vec3f u = particles::cpu::far_velocity(ws.far, xf, yf, zf);
        out.u[i] += float(r[0]) + u.x;
        out.v[i] += float(r[1]) + u.y;
        out.w[i] += float(r[2]) + u.z;
        if (want_gradient) {
          float g[9];
          particles::cpu::far_gradient(ws.far, xf, yf, zf, g);
          for (int q = 0; q < 9; ++q)
            if (out.grad[q]) out.grad[q][i] += float(r[3 + q]) + g[q];
        }
      }
    }
  }
}

}  // namespace rw::panel
