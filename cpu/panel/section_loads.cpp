#include "cpu/panel/section_loads.hpp"

#include <cmath>

#include "common/units.hpp"

namespace rw::panel {
namespace {

// Kutta-Joukowski force rho^-1 F = Q x (net circulation x segment) of the chordwise (side)
// segments of the lattice, lumped on the panels: f[p] (m^4/s^2 per unit density).
void side_segment_forces(const SurfacePanels& s, const double* gamma, const Vec3* q,
                         std::vector<Vec3>& f) {
  f.assign(s.panels(), Vec3{});
  // Neighbour across the c3->c0 and c1->c2 sides of a ring: the root-side (j - 1) and tip-side
  // (j + 1) strips for sense +1, swapped for sense -1 (surface_panels.hpp corner order).
  const int nb30 = s.sense > 0 ? -1 : 1, nb12 = -nb30;
  for (int j = 0; j < s.ns; ++j)
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      const auto c = s.ring_corners(p);
      // Each side segment carries the net circulation of the two rings that share it and
      // stands for the chordwise vorticity of the span between their collocation points: half
      // of each panel's width. Panel p takes the part on its side of the segment, the fraction
      // ds_p / (ds_p + ds_nb) of the segment's force (one half on a uniform mesh); a free edge
      // (root, tip: Gamma = 0 beyond) is wholly on the edge panel's side. The strip forces then
      // add up to the lattice's total Kutta-Joukowski force, and a cross flow uniform along the
      // span gives no net force (the edge segments cancel the sum of the inner ones), as the
      // continuous integral of rho Q_s dGamma/ds over a span with Gamma = 0 at both ends.
      const int nb[2] = {j + nb30, j + nb12};
      const Vec3 dl[2] = {c[0] - c[3], c[2] - c[1]};
      for (int e = 0; e < 2; ++e) {
        const bool inner = nb[e] >= 0 && nb[e] < s.ns;
        const int pn = nb[e] * s.nc + i;
        const double g_nb = inner ? gamma[pn] : 0.0;
        const double share = inner ? s.ds[p] / (s.ds[p] + s.ds[pn]) : 1.0;
        f[p] += cross(q[p], dl[e]) * (share * (gamma[p] - g_nb));
      }
    }
}

Vec3 ring_centre(const std::array<Vec3, 4>& c) { return (c[0] + c[1] + c[2] + c[3]) * 0.25; }
}  // namespace

void pressure_jumps(const SurfacePanels& s, const double* gamma, const double* dgamma_dt,
                    const Vec3* q, double rho, std::vector<double>& dp,
                    std::vector<Vec3>& first_moment) {
  dp.assign(s.panels(), 0.0);
  first_moment.assign(s.panels(), Vec3{});
  std::vector<Vec3> side;
  side_segment_forces(s, gamma, q, side);
  for (int j = 0; j < s.ns; ++j)
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      const auto c = s.ring_corners(p);
      const Vec3& n = s.normal[p];
      // Bound segment: the ring's leading segment, shared with the trailing segment of ring i-1.
      const double g_c = i > 0 ? gamma[p - 1] : 0.0;
      const double bound = rho * dot(cross(q[p], c[1] - c[0]), n) * (gamma[p] - g_c);
      const double rest = rho * (dot(side[p], n) + dgamma_dt[p] * s.area[p]);
      dp[p] = (bound + rest) / s.area[p];
      first_moment[p] = (c[0] + c[1]) * (0.5 * bound) + ring_centre(c) * rest;
    }
}

void section_loads(const SurfacePanels& s, const BladeGeometry& g, const std::vector<double>& dp,
                   const std::vector<Vec3>& first_moment, const double* gamma,
                   const SectionConditions& flow, const SectionPolars* polars,
                   std::vector<SectionLoad>& out) {
  out.assign(s.ns, SectionLoad{});
  const double rho = flow.density;
  const Vec3& free_stream = flow.free_stream;
  const double sg = s.sense;
  // Sections are annuli (r = const), normal to the relative flow of the rotation: the blade-
  // element loading dL/dr, the effective angle of attack and the tables refer to them. The
  // lattice strips are cut along straight chordwise lines instead, which the rotational flow
  // -Omega x x crosses at the angle y / r (y: chordwise distance from the radial line through
  // the shaft, up to 0.6 rad at the root of a rotor with a 0.2 R cutout). The Kutta-Joukowski
  // force of that cross flow on the side segments, rho Q_s dGamma/ds, moves lift from one
  // straight strip to the next (and, near a free edge where dGamma/ds is large, puts a spike on
  // the narrow tip strip and a negative load on the root strip) but has no counterpart on an
  // annulus, where the flow does not cross the section boundaries: it is taken out of the
  // section loads here. It is the cross flow of the blade's own motion (spanwise component of
  // the body velocity): uniform along the span for a rigid blade (-Omega y cos(precone)), so its
  // side forces add up to zero over the span (side_segment_forces) and the rotor totals keep the
  // lattice's total force. Cross flow of the free stream and the wake crosses annuli too and stays.
  // The panel pressure jumps (acoustic sources) keep the whole lattice force.
  std::vector<Vec3> q_body(s.panels());
  for (int p = 0; p < s.panels(); ++p) q_body[p] = s.tau_s[p] * -dot(s.body_vel[p], s.tau_s[p]);
  std::vector<Vec3> exchange;
  side_segment_forces(s, gamma, q_body.data(), exchange);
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
    L.mach = L.speed / flow.speed_of_sound;
    // The chord line's rotation relative to the blade frame: control pitch and elastic twist.
    const Vec3 wle = vle - cross(flow.blade_frame_omega, le);
    const Vec3 wte = vte - cross(flow.blade_frame_omega, te);
    L.pitch_rate = dot(wle - wte, nc) / norm(te - le);
    const double qdyn = 0.5 * rho * L.speed * L.speed;
    // Strip force and its moment about the quarter chord (the exchange acts at the ring's centre,
    // where its side segments are).
    Vec3 f{}, m{};
    for (int i = 0; i < s.nc; ++i) {
      const int p = j * s.nc + i;
      const double fp = dp[p] * s.area[p], fx = rho * dot(exchange[p], s.normal[p]);
      f += s.normal[p] * (fp - fx);
      const Vec3 arm =
          first_moment[p] - L.position * fp - (ring_centre(s.ring_corners(p)) - L.position) * fx;
      m += cross(arm, s.normal[p]);
    }
    f = f / L.width;
    const double m_nose_up = sg * dot(m, es) / L.width;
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
    // The loads above act at the quarter chord, where the circulatory lift of a pitching and
    // plunging section acts at any frequency (Theodorsen). What the tables, being steady, leave
    // out is the moment of the chordwise loading that is not the steady one:
    // - lattice: the pressure jumps' own moment about the quarter chord, less the mean line's
    //   steady moment (which the table holds, with the viscous part). It holds the non-
    //   circulatory moment -pi rho b^2 (V b dtheta/dt + b/2 d2h/dt2 + 3/8 b^2 d2theta/dt2),
    //   the pitch damping the blades' torsion modes get from the air, and the moment of the
    //   chordwise gradient of a passing vortex's downwash (blade-vortex interaction);
    // - theodorsen: the rate term alone (the pitch acceleration's added inertia, 3 pi/128 rho c^4,
    //   is under 3 % of the HART II sections' polar inertia; the plunge term is left out too).
    switch (flow.unsteady_moment) {
      case UnsteadyMoment::lattice:
        L.cm_unsteady = m_nose_up / (qdyn * L.chord * L.chord) - g.camber_moment(L.r);
        break;
      case UnsteadyMoment::theodorsen:
        L.cm_unsteady = -0.25 * pi * L.chord * L.pitch_rate / L.speed;
        break;
      case UnsteadyMoment::none:
        break;
    }
    L.cm += L.cm_unsteady;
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
