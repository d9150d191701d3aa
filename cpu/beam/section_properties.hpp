#pragma once
// Cross-section properties of a beam and the 6x6 matrices the intrinsic equations use.
// Section frame b: b1 along the reference axis, b2 chordwise towards the leading edge (lag
// direction), b3 normal to the chord (flap direction). Strain measures, in the deformed frame B:
// [gamma11, 2 gamma12, 2 gamma13, kappa1, kappa2, kappa3]; resultants [F1, F2, F3, M1, M2, M3].
// Bending about b2 (kappa2) is flap, about b3 (kappa3) is lag.
#include <Eigen/Dense>
#include <string>

namespace rw::beam {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct SectionProperties {
  double EA = 0.0;         // axial stiffness [N]
  double GA2 = 1e12;       // shear stiffness, chordwise [N] (default: practically rigid)
  double GA3 = 1e12;       // shear stiffness, flapwise [N]
  double GJ = 0.0;         // torsional stiffness [N m^2]
  double EI2 = 0.0;        // flap bending stiffness (about b2) [N m^2]
  double EI3 = 0.0;        // lag bending stiffness (about b3) [N m^2]
  double tension_y = 0.0;  // tension-axis offset from the reference axis along b2 [m]
  double tension_z = 0.0;  // along b3 [m]
  double mass = 0.0;       // mass per length [kg/m]
  double I11 = 0.0;        // polar mass moment of inertia per length about the c.g. [kg m^2/m]
  double I22 = 0.0;        // about the b2 axis through the c.g. (flap rotary inertia) [kg m^2/m]
  double I33 = 0.0;        // about the b3 axis through the c.g. (lag rotary inertia) [kg m^2/m]
  double cg_y = 0.0;       // centre-of-gravity offset from the reference axis along b2 [m]
  double cg_z = 0.0;       // along b3 [m]
};

// Stiffness about the reference axis. The axial strain at the tension axis is
// gamma11 + z_t kappa2 - y_t kappa3 (Hodges, Nonlinear Composite Beam Theory, AIAA 2006),
// so S = A^T diag(EA, GA2, GA3, GJ, EI2, EI3) A; the shear centre is taken on the reference axis.
Mat6 stiffness_matrix(const SectionProperties& s);
// Compliance S^-1 (the mixed formulation needs strains from resultants).
Mat6 compliance_matrix(const SectionProperties& s);
// Mass matrix about the reference point: [P; H] = M [V; Omega] with P = m (V + Omega x xi) and
// H = m xi x V + I_ref Omega, xi = (0, cg_y, cg_z) and I_ref = I_cg + m (xi.xi 1 - xi xi^T)
// (rigid-section kinematics of the cross-section mass).
Mat6 mass_matrix(const SectionProperties& s);

// Throws rw::InputError naming `where` (file/key) and the offending field if a value is
// non-physical (negative or zero stiffness, negative mass or inertia).
void validate(const SectionProperties& s, const std::string& where);

}  // namespace rw::beam
