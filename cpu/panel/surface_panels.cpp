#include "cpu/panel/surface_panels.hpp"

#include <cmath>

namespace rw::panel {

std::array<Vec3, 4> SurfacePanels::ring_corners(int p) const {
  const int i = p % nc, j = p / nc;
  if (sense > 0)
    return {ring[idx(i, j)], ring[idx(i, j + 1)], ring[idx(i + 1, j + 1)], ring[idx(i + 1, j)]};
  return {ring[idx(i, j + 1)], ring[idx(i, j)], ring[idx(i + 1, j)], ring[idx(i + 1, j + 1)]};
}

std::array<Vec3, 4> strip_corners(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int j,
                                  int sense) {
  if (sense > 0) return {a[j], a[j + 1], b[j + 1], b[j]};
  return {a[j + 1], a[j], b[j], b[j + 1]};
}

void build_surface_panels(const std::vector<Vec3>& nodes, const std::vector<Vec3>& node_vel, int nc,
                          int ns, int sense, SurfacePanels& s) {
  s.nc = nc;
  s.ns = ns;
  s.sense = sense;
  s.node = nodes;
  s.node_vel = node_vel;
  const int nn = (nc + 1) * (ns + 1), np = nc * ns;
  s.ring.resize(nn);
  for (int j = 0; j <= ns; ++j) {
    for (int i = 0; i < nc; ++i) {
      const Vec3 a = nodes[s.idx(i, j)], b = nodes[s.idx(i + 1, j)];
      s.ring[s.idx(i, j)] = a + (b - a) * 0.25;
    }
    // The last ring node sits a quarter of the last panel behind the trailing edge (K&P 12.3).
    const Vec3 te = nodes[s.idx(nc, j)], pre = nodes[s.idx(nc - 1, j)];
    s.ring[s.idx(nc, j)] = te + (te - pre) * 0.25;
  }
  s.colloc.resize(np);
  s.normal.resize(np);
  s.tau_c.resize(np);
  s.tau_s.resize(np);
  s.body_vel.resize(np);
  s.area.resize(np);
  s.dc.resize(np);
  s.ds.resize(np);
  for (int j = 0; j < ns; ++j)
    for (int i = 0; i < nc; ++i) {
      const int p = j * nc + i;
      const Vec3 a = nodes[s.idx(i, j)], b = nodes[s.idx(i + 1, j)];
      const Vec3 c = nodes[s.idx(i + 1, j + 1)], d = nodes[s.idx(i, j + 1)];
      // Collocation at three-quarter chord, mid-span (bilinear point xi = 0.75, eta = 0.5).
      s.colloc[p] = (a + (b - a) * 0.75 + d + (c - d) * 0.75) * 0.5;
      const Vec3 va = node_vel[s.idx(i, j)], vb = node_vel[s.idx(i + 1, j)];
      const Vec3 vc = node_vel[s.idx(i + 1, j + 1)], vd = node_vel[s.idx(i, j + 1)];
      s.body_vel[p] = (va + (vb - va) * 0.75 + vd + (vc - vd) * 0.75) * 0.5;
      // Normal from the diagonals: (c - a) x (d - b) = 2 (chord x span) for a planar panel.
      const Vec3 n = cross(c - a, d - b) * static_cast<double>(sense);
      const double nn2 = norm(n);
      s.normal[p] = n / nn2;
      s.area[p] = 0.5 * nn2;
      const Vec3 tc = (b + c - a - d) * 0.5, ts = (c + d - a - b) * 0.5;
      s.dc[p] = norm(tc);
      s.ds[p] = norm(ts);
      s.tau_c[p] = tc / s.dc[p];
      s.tau_s[p] = ts / s.ds[p];
    }
  s.te.resize(ns + 1);
  s.te_dir.resize(ns + 1);
  s.te_vel.resize(ns + 1);
  for (int j = 0; j <= ns; ++j) {
    const Vec3 te = nodes[s.idx(nc, j)], pre = nodes[s.idx(nc - 1, j)];
    s.te[j] = s.ring[s.idx(nc, j)];
    // A zero-chord node (elliptic tip) takes the chord direction of its strip.
    const int jj = j < ns ? j : ns - 1;
    s.te_dir[j] = norm(te - pre) > 1e-12 ? (te - pre) / norm(te - pre) : s.tau_c[jj * nc + nc - 1];
    const Vec3 vte = node_vel[s.idx(nc, j)], vpre = node_vel[s.idx(nc - 1, j)];
    s.te_vel[j] = vte + (vte - vpre) * 0.25;
  }
}

}  // namespace rw::panel
