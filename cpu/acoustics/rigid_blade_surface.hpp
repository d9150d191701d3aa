#pragma once
// Surface source history of a rigid rotor of straight, untapered blades with a symmetric NACA
// 4-digit section at constant pitch, meshed like the panel method's lifting surface (cosine
// chordwise, uniform spanwise). Used where no aerodynamic solution is at hand: thickness noise of
// a hovering rotor (UH-1H case), the panel-versus-compact verification and the benchmarks. A
// pressure-jump field may be imposed per panel (zero by default: thickness only).
#include <functional>

#include "cpu/acoustics/surface_source.hpp"

namespace rw::acoustics {

struct RigidBladeRotor {
  int blade_count = 2;
  double radius_m = 1.0;
  double root_cutout_m = 0.2;
  double chord_m = 0.1;
  double thickness_ratio = 0.12;   // NACA 00xx: xx / 100
  double pitch_rad = 0.0;          // constant pitch of the chord line, nose up positive
  double pitch_axis_chord = 0.25;  // chordwise position of the feathering axis (fraction of chord)
  double omega_rad_s = 100.0;      // right-handed about +z
  double psi0_rad = 0.0;           // azimuth of blade 0 at tau = 0 (e_r = (cos, sin, 0))
  int chordwise_panels = 10;
  int spanwise_panels = 30;
};

// Half thickness of the NACA 4-digit symmetric section with closed trailing edge
// (Abbott & von Doenhoff, eq. 6.2 with the last coefficient -0.1036), x in [0, 1] of chord.
double naca4_half_thickness(double x_over_c, double thickness_ratio);

// Chordwise panel edges (fractions of chord, cosine spacing, n + 1 values from 0 to 1).
std::vector<double> cosine_chord_edges(int n);

// Area of the faceted section (both sides, trapezoids between panel edges), m^2; with the
// chordwise position of its centroid (fraction of chord): what a compact line of the same blade
// should carry.
struct SectionProperties {
  double area_m2;
  double centroid_chord;
};
SectionProperties faceted_section(const RigidBladeRotor& rotor);

// Radii of the spanwise strip centres and their widths (m).
std::vector<double> strip_radii(const RigidBladeRotor& rotor);

// One revolution sampled at n_steps source times (periodic). pressure_jump(blade, panel_index,
// psi_rad) gives p_lower - p_upper (Pa) when set; panel index = j * chordwise_panels + i.
SurfaceSourceHistory rigid_blade_history(
    const RigidBladeRotor& rotor, int n_steps,
    const std::function<double(int, int, double)>& pressure_jump = {});

}  // namespace rw::acoustics
