#pragma once
// Loads of the thin lifting surface: pressure jump per panel from the unsteady Bernoulli equation
// (Katz & Plotkin, Low-Speed Aerodynamics, 2nd ed., eq. 13.150), section forces per spanwise strip,
// the effective angle of attack that the computed lift implies (free wake fully included), and the
// section drag and pitching moment from the airfoil tables at that angle and the section Mach
// number (the paper, sec. 2.3: potential lift from the panels, viscous drag and moment from C81).
#include <vector>

#include "common/case_model.hpp"
#include "common/vec3.hpp"
#include "cpu/panel/blade_geometry.hpp"
#include "cpu/panel/surface_panels.hpp"

namespace rw::panel {

// Section drag and quarter-chord moment coefficients at radius r (m), alpha (rad), Mach.
class SectionPolars {
 public:
  virtual ~SectionPolars() = default;
  virtual double cd(double r, double alpha, double mach) const = 0;
  virtual double cm(double r, double alpha, double mach) const = 0;
};

// Pressure jump p_lower - p_upper (Pa) of every panel, "upper" on the side the normal points to,
// from the unsteady Bernoulli equation for a thin surface (K&P eq. 13.150):
//   dp = rho [ Q . grad(Gamma) + dGamma/dt ],
// with Q the velocity of the fluid relative to the panel (free stream + wake-induced - body
// velocity) at the collocation point. The convective term is evaluated as the Kutta-Joukowski
// force rho Q x (net circulation x segment) on the lattice segments that bound the panel's ring,
// divided by the panel area: the bound (spanwise) segment with Gamma_ij - Gamma_i-1,j is K&P's
// Q . tau_c dGamma/dc term, the chordwise side segments with Gamma_ij - Gamma_i,j+-1 their
// Q . tau_s dGamma/ds term, without assuming orthogonal panel edges (curved planforms). A side
// segment's force is shared by its two panels in proportion to their spanwise widths, and a free
// edge's (root, tip) belongs wholly to its panel, so that the panel forces add up to the
// lattice's total force (see section_loads.cpp).
// gamma, dgamma_dt: this blade's nc * ns values. first_moment: where on the panel its normal
// force dp * area acts, as that force's first moment sum_k x_k F_k (N m, hub frame) over its parts:
// the bound segment's Kutta-Joukowski force at the segment's middle, the side segments' and the
// dGamma/dt term's (pressure uniform over the ring) at the ring's centre.
void pressure_jumps(const SurfacePanels& s, const double* gamma, const double* dgamma_dt,
                    const Vec3* q, double rho, std::vector<double>& dp,
                    std::vector<Vec3>& first_moment);

struct SectionLoad {
  double r = 0.0;      // m, strip mid-span radius
  double chord = 0.0;  // m
  double width = 0.0;  // m, spanwise width of the strip
  double dL_dr = 0.0;  // N/m, lift normal to the effective inflow
  double dD_dr = 0.0;  // N/m, profile drag from the table, along the effective inflow
  double dM_dr = 0.0;  // N m/m, quarter-chord moment (table and unsteady part), nose up positive
  double cn = 0.0;     // normal force coefficient (normal to the chord)
  double cm = 0.0;     // the table's and the unsteady part (cm_unsteady)
  double cm_unsteady = 0.0;  // what SectionConditions::unsteady_moment adds
  double cn_m2 = 0.0;        // cn * Mach^2
  double cl = 0.0;           // lift coefficient
  double alpha_eff = 0.0;    // rad
  double mach = 0.0;         // from the kinematic velocity normal to the span
  double speed = 0.0;        // m/s, same velocity
  double pitch_rate = 0.0;   // rad/s, of the chord line relative to the blade frame, nose up
  double gamma = 0.0;        // m^2/s, bound circulation (trailing-edge ring strength)
  Vec3 position;             // quarter-chord point, hub frame
  Vec3 force;                // N/m, hub frame
  Vec3 moment;               // N m/m, hub frame
};

// The flow and the frame the section loads are found in.
struct SectionConditions {
  Vec3 free_stream;  // m/s, hub frame
  // rad/s: the blade frame's angular velocity (hub frame, about the hub centre). The sections'
  // pitch rate is their chord line's rotation relative to it.
  Vec3 blade_frame_omega;
  double density = 1.225, speed_of_sound = 340.3;
  // What is added to the table's steady quarter-chord moment (common/case_model.hpp).
  UnsteadyMoment unsteady_moment = UnsteadyMoment::lattice;
};

// Section loads of every strip from the panel pressure jumps, as loads of annular sections: less
// the lift that the blade's own rotational cross flow moves across the straight strip boundaries
// (section_loads.cpp says why). polars may be null (potential lift only: drag and the table's
// moment zero).
void section_loads(const SurfacePanels& s, const BladeGeometry& g, const std::vector<double>& dp,
                   const std::vector<Vec3>& first_moment, const double* gamma,
                   const SectionConditions& flow, const SectionPolars* polars,
                   std::vector<SectionLoad>& out);

}  // namespace rw::panel
