#pragma once
// The structural model of one rotor blade as the aeroelastic coupling sees it: built from a plain
// BeamModel, given section loads once per time step, advanced by BDF2, read at any span station.
//
// Frames and conventions (SI, radians):
//   Hub frame a (rotating with the rotor): origin at the hub centre, x radial along the unconed
//   blade, z along the shaft in the direction of the rotor angular velocity (Omega = Omega e_z),
//   y = z x x, i.e. the direction of blade motion (towards the leading edge).
//   Reference line: straight, from the clamp radius r.front() to the tip r.back(), coned up by the
//   precone angle: x0(r) = r (cos beta_p, 0, sin beta_p); r is measured along it from the hub.
//   Undeformed section frame b(r) = R_y(-beta_p) R_x(twist(r)): b1 along the reference line, b2
//   chordwise to the leading edge, b3 flapwise (up). The pitch-bearing rotation is not part of b:
//   it is the prescribed rotation theta about b1 of the clamped root section, so pitch changes in
//   time enter the dynamics (and the rates) like any other motion.
//   Deformed section frame B(r) = R(c(r)) b(r), c the Wiener-Milenkovic parameters read below.
// Readers return, in a components: the displacement u(r) of the reference line from x0(r), the
// orientation matrix of B (columns B1, B2, B3), and the velocity u_dot and angular velocity of the
// section relative to frame a (the rotor's own Omega x position is not included). Stations inboard
// of the clamp read the rigid root; stations outboard of the tip are an InputError.
#include <string>
#include <vector>

#include "cpu/beam/beam_system.hpp"
#include "cpu/beam/modal_analysis.hpp"

namespace rw::beam {

struct BeamModel {
  std::string name = "BeamModel";           // file or key path used in error messages
  std::vector<double> r;                    // stations from the hub centre [m], increasing
  std::vector<SectionProperties> sections;  // one per station, interpolated linearly between
  std::vector<double> twist;                // pre-twist about b1 per station [rad] (empty: none)
  int n_elements = 20;                      // equal elements from r.front() to r.back()
  double precone = 0.0;                     // [rad], positive tip up
  double pitch = 0.0;                       // initial pitch-bearing rotation [rad], nose up
  double omega = 0.0;                       // rotor speed [rad/s]
  V3<double> gravity{};                     // [m/s^2], hub frame a
};

// Throws rw::InputError naming model.name, the key and what was expected.
void validate(const BeamModel& model);

class BladeStructure {
 public:
  explicit BladeStructure(const BeamModel& model);

  void set_rotation_speed(double omega_rad_s);
  void set_pitch(double theta_rad);
  void set_gravity(const V3<double>& g);
  // Force and moment per unit length [N/m, N m/m] at span stations r [m] (increasing), hub-frame
  // components, acting at `offset` (per station: (0, chordwise, flapwise) in the section frame B
  // [m], e.g. the aerodynamic centre). Linear between stations, zero outside them; each element
  // receives the exact mean of that distribution over its length (force preserving).
  void set_section_loads(const std::vector<double>& r, const std::vector<V3<double>>& force,
                         const std::vector<V3<double>>& moment,
                         const std::vector<V3<double>>& offset);
  // Loads already reduced to the elements (one per element, e.g. by a force- and moment-
  // preserving transfer): replaces every element's distributed load. InputError on a size mismatch.
  void set_element_loads(const std::vector<DistributedLoad>& per_element);

  // Steady state in the rotating frame under the current loads, pitch and speed (raised over
  // `load_steps`); it becomes the initial condition of the time integration (at rest in a).
  NewtonReport steady(int load_steps = 1);
  // One time step: backward Euler after steady() or construction, BDF2 afterwards.
  NewtonReport advance(double dt);
  double time() const { return m_system.time(); }
  // See BeamSystem::set_jacobian_reuse (default on).
  void set_jacobian_reuse(bool on) { m_system.set_jacobian_reuse(on); }

  V3<double> deflection(double r) const;
  V3<double> position(double r) const;             // x0(r) + u(r)
  M3<double> rotation(double r) const;             // B -> a
  V3<double> rotation_parameters(double r) const;  // Wiener-Milenkovic, B = R(c) b
  V3<double> velocity(double r) const;
  V3<double> angular_velocity(double r) const;
  V3<double> root_force() const { return m_system.reaction_force(0); }    // on the blade [N]
  V3<double> root_moment() const { return m_system.reaction_moment(0); }  // [N m]

  std::vector<BeamMode> modes(int count) const { return modal_analysis(m_system, count); }
  const BeamSystem& system() const { return m_system; }
  double root_radius() const { return m_r.front(); }
  double tip_radius() const { return m_r.back(); }

 private:
  struct Located {
    int element;
    double weight;  // 0 at node element, 1 at node element + 1
  };
  Located locate(double r) const;
  M3<double> undeformed_frame(double r) const;
  double twist_at(double r) const;
  // Parameters and their rates at r, both nodes on one chart.
  void interpolate_rotation(double r, V3<double>& c, V3<double>& c_dot) const;

  BeamModel m_model;
  std::vector<double> m_r;  // node stations [m]
  BeamSystem m_system;
  V3<double> m_span{};  // unit vector of the reference line in a
};

}  // namespace rw::beam
