#pragma once
// Compact-line rotor source: blades as lines of span stations, each a compact acoustic element
// with its cross-section area (thickness) and section loads (loading), rotating rigidly about the
// hub's +z axis. This is the input other codes (blade-element, lifting-line, CFD) hand over, and
// what the ANOPP2 comparison uses.
//
// Conventions (hub axes): blade b at azimuth psi_b(tau) = psi0 + 2 pi b / B + omega tau,
// radial unit vector e_r = (cos psi, sin psi, 0), direction of motion e_m = sign(omega) (-sin psi,
// cos psi, 0). Section loads are per unit span and act ON THE FLUID: f = f_axial e_z +
// f_radial e_r + f_tangential e_m (a propeller pushing air along -z has f_axial < 0; profile drag
// drags air along e_m, f_tangential > 0). Loads are steady in the rotating frame unless an
// azimuth-resolved table is given (forward flight: the periodic loads of a trimmed rotor).
#include <string>
#include <vector>

#include "cpu/acoustics/emission_set.hpp"
#include "cpu/acoustics/medium.hpp"
#include "cpu/acoustics/source_time_axis.hpp"

namespace rw::acoustics {

struct CompactLineStation {
  double radius_m = 0.0;
  double span_m = 0.0;   // radial length of the element
  double area_m2 = 0.0;  // cross-section area (volume = area x span)
  double f_axial_n_m = 0.0;
  double f_radial_n_m = 0.0;
  double f_tangential_n_m = 0.0;
};

struct SectionLoad {
  double f_axial_n_m = 0.0;
  double f_radial_n_m = 0.0;
  double f_tangential_n_m = 0.0;
};

struct CompactLineRotor {
  int blade_count = 2;
  double omega_rad_s = 0.0;  // positive: right-handed about +z
  double psi0_rad = 0.0;     // azimuth of blade 0 at tau = 0
  std::vector<CompactLineStation> stations;
  // Optional azimuth-resolved loads: loads_by_azimuth[m][i] for station i at blade azimuth
  // psi_m = 2 pi m / M (M >= 4). When given they replace the stations' steady loads and are
  // interpolated periodically in azimuth by 4-point Lagrange (fourth order). Every blade follows
  // the same azimuthal history (periodic steady state).
  std::vector<std::vector<SectionLoad>> loads_by_azimuth;
};

// Section load of station i at blade azimuth psi (rad): steady, or interpolated from the table.
SectionLoad section_load(const CompactLineRotor& rotor, std::size_t station, double psi_rad);

// Samples every blade's stations on the time axis, in the medium frame (hub at V tau).
// Kinematics are exact for rigid rotation plus uniform hub motion; the loading rate is taken by
// source_time_derivative (second-order central differences), as it is for any recorded history.
EmissionSet compact_line_emission(const CompactLineRotor& rotor, const HubMotion& motion,
                                  const SourceTimeAxis& axis, bool include_thickness = true,
                                  bool include_loading = true);

// Reads stations from a CSV file with the header
//   radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m
// ('#' lines are comments). Bad files raise InputError naming file, line and column.
std::vector<CompactLineStation> read_compact_line_csv(const std::string& path);

// Reads a compact-line file, steady (header above) or azimuth-resolved with the header
//   psi_deg,radius_m,span_m,area_m2,f_axial_N_per_m,f_radial_N_per_m,f_tangential_N_per_m
// where rows come in blocks of equal psi_deg (uniformly spaced from 0 up to below 360 deg), each
// block listing the same stations in the same order. Returns a rotor with stations (and
// loads_by_azimuth); blade count and speed are left to the caller.
CompactLineRotor read_compact_line_file(const std::string& path);

// Element spans for stations whose element interfaces lie halfway between stations, the first at
// r_hub and the last at r_tip (the blade-element convention of CCBlade and ANOPP2 inputs).
std::vector<double> midpoint_spans(const std::vector<double>& radii_m, double r_hub_m,
                                   double r_tip_m);

}  // namespace rw::acoustics
