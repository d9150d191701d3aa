#pragma once
// The mean (camber) surface of one blade as a structured grid of nodes, in the blade frame B: the
// hub frame turned to the blade's azimuth (x_B radial in the disc plane, y_B the direction of
// rotation, z_B along the shaft). Built from the case's stations (chord, twist, sweep, mean line,
// root cutout, precone, pitch axis) and, for the elastic coupling, from per-node displacement and
// rotation of the pitch-axis section (zero for rigid blades), so the mesh follows the beam.
//
// Node (i, j): i = 0..nc chordwise from the leading edge, j = 0..ns spanwise from the root; stored
// at index j * (nc + 1) + i (a section's nodes are contiguous).
#include <span>
#include <vector>

#include "common/case_model.hpp"
#include "common/vec3.hpp"
#include "cpu/panel/camber_line.hpp"

namespace rw::panel {

// Deflection of the section at one spanwise node, in the blade frame B, from the beam.
struct StationDeflection {
  Vec3 displacement;      // m, of the pitch-axis point
  Vec3 rotation;          // rad, rotation vector (axis * angle) of the section, applied after pitch
  Vec3 velocity;          // m/s, time derivative of displacement in B
  Vec3 angular_velocity;  // rad/s, of the section in B
};

class BladeGeometry {
 public:
  BladeGeometry(const Rotor& rotor, const Discretisation& disc);

  int chordwise_panels() const { return m_nc; }
  int spanwise_panels() const { return m_ns; }
  int node_count() const { return (m_nc + 1) * (m_ns + 1); }
  int sense() const { return m_sense; }  // +1 counter-clockwise, -1 clockwise seen from above
  const std::vector<double>& node_radius() const { return m_r; }      // m, ns + 1
  const std::vector<double>& chord_fraction() const { return m_xc; }  // nc + 1
  const std::vector<double>& node_chord() const { return m_chord; }   // m, ns + 1
  // Radius (m) and chord (m) at the middle of spanwise strip j.
  double strip_radius(int j) const { return 0.5 * (m_r[j] + m_r[j + 1]); }
  double strip_chord(int j) const { return 0.5 * (m_chord[j] + m_chord[j + 1]); }
  // Interpolation weights of the case's airfoil stations at radius r: airfoil indices a, b and
  // weight w of b (linear in r between stations, clamped at the ends).
  void airfoil_weights(double r, int& a, int& b, double& w) const;
  // Zero-lift angle (rad) of the mean line at radius r (blended like the camber).
  double zero_lift_angle(double r) const;
  // Steady quarter-chord moment coefficient of the mean line at radius r on this lattice's
  // chordwise panels (CamberLine::lattice_quarter_chord_moment), blended alike.
  double camber_moment(double r) const;

  // Node positions (m) and velocities relative to the rotating blade frame (m/s: pitch rate and
  // elastic motion) in B, for pitch angle theta (rad) at the bearing and its rate (rad/s).
  // deflections: empty (rigid) or one per spanwise node.
  void build(double pitch_rad, double pitch_rate_rad_s,
             std::span<const StationDeflection> deflections, std::vector<Vec3>& x,
             std::vector<Vec3>& v) const;

 private:
  int m_nc = 0, m_ns = 0, m_sense = 1;
  double m_precone = 0.0, m_pitch_axis = 0.25;
  std::vector<double> m_r, m_xc, m_chord, m_twist, m_sweep;
  std::vector<double> m_camber;       // z/c at node (i, j), index as the nodes
  std::vector<double> m_line_moment;  // per mean line, see camber_moment
  std::vector<double> m_station_r;
  std::vector<int> m_station_airfoil;  // index into m_lines per station
  std::vector<CamberLine> m_lines;     // per case airfoil
};

// Rotation matrix of a rotation vector (Rodrigues' formula), applied to v.
Vec3 rotate_by_vector(const Vec3& rotation, const Vec3& v);
// Rotation of v about unit axis e by angle a.
Vec3 rotate_about(const Vec3& e, double a, const Vec3& v);

}  // namespace rw::panel
