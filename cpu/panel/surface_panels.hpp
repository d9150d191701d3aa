#pragma once
// Vortex-ring lattice on a blade's mean surface (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed.,
// sec. 12.3 and 13.12): each geometric panel carries a ring whose leading segment lies on the
// panel's quarter-chord line and whose collocation point is at the panel's three-quarter chord,
// which reproduces the 2D lift slope 2 pi and places the Kutta condition at the trailing edge
// (the last ring's trailing segment is a quarter panel behind it, where the near-wake strip
// starts). Panel (i, j) has index j * nc + i.
#include <array>
#include <vector>

#include "common/vec3.hpp"

namespace rw::panel {

struct SurfacePanels {
  int nc = 0, ns = 0, sense = 1;
  std::vector<Vec3> node;      // geometric nodes (nc+1)(ns+1), index j*(nc+1)+i
  std::vector<Vec3> node_vel;  // their body velocities, m/s
  std::vector<Vec3> ring;      // ring nodes, same indexing
  // Per panel:
  std::vector<Vec3> colloc, normal, tau_c, tau_s;
  std::vector<Vec3> body_vel;        // m/s, body velocity at the collocation point
  std::vector<double> area, dc, ds;  // m^2, chordwise and spanwise extents (m)
  // Per spanwise node (ns + 1): the trailing-edge ring node, the unit direction continuing the
  // last panel's chord line, and the body velocity there.
  std::vector<Vec3> te, te_dir, te_vel;

  int panels() const { return nc * ns; }
  int idx(int i, int j) const { return j * (nc + 1) + i; }
  // Corners c0..c3 of the ring of panel p in the convention of common/panel_ring.hpp.
  std::array<Vec3, 4> ring_corners(int p) const;
};

// Fills everything from geometric nodes and their velocities (hub frame). sense: +1 counter-
// clockwise rotor (or a wing whose span points to starboard), -1 clockwise.
void build_surface_panels(const std::vector<Vec3>& nodes, const std::vector<Vec3>& node_vel, int nc,
                          int ns, int sense, SurfacePanels& out);

// Corners of a quadrilateral ring between two node lines a (upstream, ns+1 nodes) and b
// (downstream) for strip j, with the same orientation as the blade rings of that sense.
std::array<Vec3, 4> strip_corners(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int j,
                                  int sense);

}  // namespace rw::panel
