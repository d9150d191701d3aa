#pragma once
// Rigid-rotor kinematics in the hub frame (case_model.hpp: z along the shaft, x towards the tail,
// psi = 0 with the blade over the tail). The hub is fixed in the wind tunnel; the tunnel stream
// U blows along the untilted tunnel's +x and the shaft is tilted aft by alpha_s, so in the hub
// frame the free stream is U (cos alpha_s, 0, sin alpha_s): it comes up through a disc tilted
// back (descent, positive alpha_s) and down through one tilted forward (propulsive trim). The
// hub frame is inertial; all panel and wake computations are done in it.
#include "common/case_model.hpp"
#include "common/vec3.hpp"

namespace rw::panel {

class RotorKinematics {
 public:
  // initial_azimuth_rad: azimuth of blade 0 at t = 0.
  RotorKinematics(const Case& c, double initial_azimuth_rad);

  int sense() const { return m_sense; }
  double omega() const { return m_omega; }  // rad/s, magnitude
  // Azimuth of blade k at time t (rad, measured in the direction of rotation from the tail).
  double azimuth(int blade, double t) const;
  // Blade pitch at the bearing at azimuth psi and time t, s(t) theta(psi) with theta(psi) =
  // theta_0 + theta_1c cos psi + theta_1s sin psi + sum_n (theta_nc cos n psi + theta_ns sin n psi)
  // and s the start ramp (schedule.pitch_ramp_revolutions: 3 tau^2 - 2 tau^3 over the ramp, then
  // 1), and its time rate (rad/s). The ramp spreads the starting vortex of an impulsive start over
  // the ramp's wake: the bound circulation grows smoothly instead of jumping in the first step.
  double pitch(double psi, double t) const;
  double pitch_rate(double psi, double t) const;

  // A move of the controls: from `from` at time start (s) to the case's over duration (s), along
  // the start ramp's curve. A step at once puts a Dirac in the pitch rate; the loads' dGamma/dt
  // and the lattice's pitching moment see it as an impulse that rings the torsion mode.
  struct ControlMove {
    PitchControl from;
    double start = 0.0, duration = 0.0;  // s; duration 0: no move under way
  };
  // Moves the controls to `to`, from those in force at time t, over duration_s (0: at once).
  void move_controls(const PitchControl& to, double t, double duration_s);
  const ControlMove& control_move() const { return m_move; }
  // Takes up a move saved from another instance whose target is this one's controls.
  void resume_control_move(const ControlMove& move) { m_move = move; }
  Vec3 free_stream() const { return m_free_stream; }  // m/s, hub frame
  // Blade frame B at azimuth psi -> hub frame (rotation about z by sense * psi).
  Vec3 to_hub(const Vec3& b, double psi) const;
  // Angular velocity of the rotor, rad/s, hub frame.
  Vec3 omega_vector() const { return Vec3{0.0, 0.0, m_sense * m_omega}; }

 private:
  int m_sense = 1;
  double m_omega = 0.0, m_psi0 = 0.0;
  double m_ramp_s = 0.0;  // pitch ramp duration, s (0: none)
  double ramp(double t, double* rate) const;
  // Weight of the target controls against the move's starting ones at time t, and its rate.
  double move_weight(double t, double* rate) const;
  int m_blades = 1;
  PitchControl m_pitch;  // the target, in force once a move is over
  ControlMove m_move;
  Vec3 m_free_stream;
};

}  // namespace rw::panel
