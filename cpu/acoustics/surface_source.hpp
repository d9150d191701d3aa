#pragma once
// Surface source history: what the panel method records per source time step so that every
// mean-surface (lifting-surface) panel becomes an acoustic source (the paper, section 4, Fig. 9).
//
// Loading: from the panel pressure jump. Thickness: the lifting surface has no thickness, so each
// mean-surface panel carries two virtual panels, the upper and lower facets of the airfoil
// between the panel's leading and trailing chordwise edges: flat facets joining the airfoil
// surface points (x_front, +-h_front) and (x_back, +-h_back) in the section plane. Their area
// vectors (outward normal times area, span width w = area / chord_length) are
//   S_upper = + area n - (h_back - h_front) w e_c,   S_lower = - area n - (h_back - h_front) w e_c,
// so that a closed airfoil section (h = 0 at leading and trailing edge) has sum S = 0 exactly
// and moves no net volume: the thickness noise is then free of a spurious monopole. Their centroids
// sit at +-(h_front + h_back)/2 along n. Blade end faces (root and tip caps) are not included;
// in hover their normal velocity vanishes.
#include <vector>

#include "common/vec3.hpp"
#include "cpu/acoustics/emission_set.hpp"
#include "cpu/acoustics/medium.hpp"

namespace rw::acoustics {

// Geometry of a mean-surface panel that does not change with time (blade-fixed section data).
struct SurfacePanelGeometry {
  double chord_length_m = 0.0;          // chordwise extent of the panel
  double half_thickness_front_m = 0.0;  // airfoil half thickness at the panel's front edge
  double half_thickness_back_m = 0.0;   // ... at its back (trailing-side) edge
};

// One panel at one source time, hub axes (non-rotating, origin at the hub).
struct SurfacePanelState {
  Vec3 centroid_m;
  Vec3 normal;     // unit normal of the mean surface, pointing to the "upper" side
  Vec3 chord_dir;  // unit vector from the panel's front edge to its back edge
  double area_m2 = 0.0;
  Vec3 velocity_m_s;       // of the centroid relative to the hub (rigid + elastic)
  Vec3 acceleration_m_s2;  // used when SurfaceSourceHistory::has_acceleration
  // p_lower - p_upper (Pa): pressure on the -n side minus that on the +n side, so the air pushes
  // the panel along +n with force pressure_jump * area and the panel pushes the fluid with -that.
  double pressure_jump_pa = 0.0;
};

struct SurfaceSourceFrame {
  double tau_s = 0.0;
  std::vector<SurfacePanelState> panels;
};

struct SurfaceSourceHistory {
  std::vector<SurfacePanelGeometry> geometry;  // one per panel, same order as frame panels
  std::vector<SurfaceSourceFrame> frames;      // uniformly spaced in tau
  bool periodic = false;          // frames span exactly one period (frame n would equal frame 0)
  bool has_acceleration = false;  // otherwise accelerations are differenced from velocities
};

// Builds the Formulation 1A samples in the medium frame. Rates (accelerations when not given,
// the virtual panels' offset velocities, d(rho0 v_n dS)/dtau and dF/dtau) come from
// source_time_derivative (second-order central differences in source time).
EmissionSet surface_emission(const SurfaceSourceHistory& history, const Medium& medium,
                             const HubMotion& motion, bool include_thickness = true,
                             bool include_loading = true);

}  // namespace rw::acoustics
