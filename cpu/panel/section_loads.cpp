#include "cpu/panel/section_loads.hpp"

#include <cmath>

#include "common/units.hpp"

namespace rw::panel {

void pressure_jumps(const SurfacePanels& s, const double* gamma, const double* dgamma_dt,
                    const Vec3* q, double rho, std::vector<double>& dp) {
  dp.assign(s.panels(), 0.0);
  // Neighbour across the c3->c0 and c1->c2 sides of a ring: the root-side (j - 1) and tip-side
  // (j + 1) strips for sense +1, swapped for sense -1 (surface_panels.hpp corner order).
  const int nb30 = s.sense > 0 ? -1 : 1, nb12 = -nb30;
  for (int j = 0; j < s.ns; ++j)
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      const auto c = s.ring_corners(p);
      // Bound segment: the ring's leading segment, shared with the trailing segment of ring i-1.
      const double g_c = i > 0 ? gamma[p - 1] : 0.0;
      Vec3 f = cross(q[p], c[1] - c[0]) * (gamma[p] - g_c);
      // Side segments, shared with the neighbouring strips: half of their force to each panel
      // (a central difference of Gamma across the span, Gamma = 0 outside). On a free edge (root,
      // tip) the outer half is dropped: the edge force rho Q x Gamma dc vanishes for flow along
      // the edge, and what remains is cross-flow through the edge from wake particles passing
      // next to it, which a lattice without a side-edge model does not resolve (kept whole, it
      // puts spikes of |cl| > 1 on the narrow root strip of a cosine-spaced rotor blade).
      const int j30 = j + nb30, j12 = j + nb12;
      const bool in30 = j30 >= 0 && j30 < s.ns, in12 = j12 >= 0 && j12 < s.ns;
      const double g30 = in30 ? gamma[j30 * s.nc + i] : 0.0;
      const double g12 = in12 ? gamma[j12 * s.nc + i] : 0.0;
      f += cross(q[p], c[0] - c[3]) * (0.5 * (gamma[p] - g30));
      f += cross(q[p], c[2] - c[1]) * (0.5 * (gamma[p] - g12));
      dp[p] = rho * (dot(f, s.normal[p]) / s.area[p] + dgamma_dt[p]);
    }
}

void section_loads(const SurfacePanels& s, const BladeGeometry& g, const std::vector<double>& dp,
                   const double* gamma, const Vec3& free_stream, const SectionPolars* polars,
                   double rho, double a, std::vector<SectionLoad>& out) {
  out.assign(s.ns, SectionLoad{});
  const double sg = s.sense;
  for (int j = 0; j < s.ns; ++j) {
    SectionLoad& L = out[j];
    const Vec3 le = (s.node[s.idx(0, j)] + s.node[s.idx(0, j + 1)]) * 0.5;
    const Vec3 te = (s.node[s.idx(s.nc, j)] + s.node[s.idx(s.nc, j + 1)]) * 0.5;
    const Vec3 vle = (s.node_vel[s.idx(0, j)] + s.node_vel[s.idx(0, j + 1)]) * 0.5;
    const Vec3 vte = (s.node_vel[s.idx(s.nc, j)] + s.node_vel[s.idx(s.nc, j + 1)]) * 0.5;
    const Vec3 mid0 = (s.node[s.idx(0, j)] + s.node[s.idx(s.nc, j)]) * 0.5;
    const Vec3 mid1 = (s.node[s.idx(0, j + 1)] + s.node[s.idx(s.nc, j + 1)]) * 0.5;
    // Section frame: chord line (LE -> TE), span direction orthogonal to it, and the normal.
    const Vec3 tc = (te - le) / norm(te - le);
    Vec3 es = mid1 - mid0;
    es -= tc * dot(es, tc);
    L.width = norm(es);
    es = es / L.width;
    const Vec3 nc = cross(tc, es) * sg;
    L.r = g.strip_radius(j);
    L.chord = norm(te - le);
    L.position = le + (te - le) * 0.25;
    L.gamma = gamma[j * s.nc + s.nc - 1];
    // Kinematic inflow at the quarter chord, in the section plane (a rigid section moves
    // linearly along the chord, so the quarter-chord velocity is interpolated exactly).
    Vec3 v = free_stream - (vle + (vte - vle) * 0.25);
    v -= es * dot(v, es);
    L.speed = norm(v);
    L.mach = L.speed / a;
    const double qdyn = 0.5 * rho * L.speed * L.speed;
    Vec3 f{};
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      f += s.normal[p] * (dp[p] * s.area[p]);
    }
    f = f / L.width;
    const double fn = dot(f, nc), fc = dot(f, tc);
    if (qdyn <= 0.0 || L.chord <= 0.0) continue;
    // Effective angle of attack implied by the potential normal force through the thin-airfoil
    // relation cn = 2 pi (alpha - alpha_0): the inflow the section actually sees, with every
    // wake effect in it (the paper, sec. 2.3).
    const double cn_pot = fn / (qdyn * L.chord);
    L.alpha_eff = g.zero_lift_angle(L.r) + cn_pot / (2.0 * pi);
    const double ca = std::cos(L.alpha_eff), sa = std::sin(L.alpha_eff);
    const Vec3 w = tc * ca + nc * sa;     // direction of the effective inflow
    const Vec3 lift = nc * ca - tc * sa;  // normal to it, in the section plane
    L.dL_dr = fn * ca - fc * sa;
    const double cd = polars ? polars->cd(L.r, L.alpha_eff, L.mach) : 0.0;
    L.cm = polars ? polars->cm(L.r, L.alpha_eff, L.mach) : 0.0;
    L.dD_dr = qdyn * L.chord * cd;
    L.dM_dr = qdyn * L.chord * L.chord * L.cm;
    L.cl = L.dL_dr / (qdyn * L.chord);
    L.cn = (L.dL_dr * ca + L.dD_dr * sa) / (qdyn * L.chord);
    L.cn_m2 = L.cn * L.mach * L.mach;
    L.force = lift * L.dL_dr + w * L.dD_dr;
    L.moment = es * (sg * L.dM_dr);
  }
}

}  // namespace rw::panel
