#pragma once
// NACA mean (camber) lines of the 4- and 5-digit families, the surface the thin-lifting-surface
// panels lie on. Abbott & von Doenhoff, Theory of Wing Sections (1959), sec. 6.4 (4-digit) and
// sec. 6.5 with table of mean-line constants (5-digit, normal and reflexed).
#include <string>
#include <vector>

namespace rw::panel {

class CamberLine {
 public:
  // designation: "0012", "2412", "23012", "23112" (reflexed), ... Only the mean-line digits matter;
  // the thickness digits are ignored here. InputError for anything else.
  explicit CamberLine(const std::string& designation);

  // Camber z/c at chord fraction x/c in [0, 1].
  double z(double x) const;
  // Slope dz/dx.
  double slope(double x) const;
  // Zero-lift angle of attack (rad) by thin-airfoil theory, Abbott & von Doenhoff eq. 4.25:
  // alpha_0 = -(1/pi) int_0^pi dz/dx (cos(theta) - 1) d(theta), x = (1 - cos theta)/2.
  // Evaluated once at construction: the section loads read it for every strip at every step.
  double zero_lift_angle() const { return m_zero_lift_angle; }
  // Quarter-chord moment coefficient by thin-airfoil theory (Abbott & von Doenhoff eq. 4.27):
  // cm_c/4 = (pi/4) (A2 - A1), A_n = (2/pi) int_0^pi dz/dx cos(n theta) d(theta). It does not
  // depend on the angle of attack: the steady moment a thin lifting surface of this mean line has.
  double quarter_chord_moment() const { return m_quarter_chord_moment; }
  // The same moment as the blades' vortex lattice has it, in two dimensions: this mean line cut
  // into panels at chord fractions xc (0 ... 1), a vortex at each panel's quarter point and the
  // flow tangent at its three-quarter point, in steady flow at zero angle of attack. It tends to
  // quarter_chord_moment() as the panels get finer (slowly: the mean lines' curvature jumps).
  double lattice_quarter_chord_moment(const std::vector<double>& xc) const;
  const std::string& designation() const { return m_designation; }

 private:
  void parse(const std::string& designation);
  double integrate_zero_lift_angle() const;
  double integrate_quarter_chord_moment() const;

  enum class Family { four_digit, five_digit, five_digit_reflexed };
  std::string m_designation;
  Family m_family = Family::four_digit;
  double m_m = 0.0;   // 4-digit: max camber; 5-digit: the constant m of the mean-line table
  double m_p = 0.0;   // 4-digit: position of max camber
  double m_k1 = 0.0;  // 5-digit constants, scaled to the design lift coefficient
  double m_k2_over_k1 = 0.0;
  double m_zero_lift_angle = 0.0;
  double m_quarter_chord_moment = 0.0;
};

}  // namespace rw::panel
