#pragma once
// The closely coupled aeroelastic rotor (DESIGN.md "Data flow", "Coupling"; the paper sec. 2.3):
// the panel/particle solver and one geometrically exact beam per blade exchange loads and
// deflections every time step.
//
// Step n (time t_n, blade geometry from the beams at t_n):
//   1. panel solve at t_n: the mesh follows the beams' displacements and rotations, and their
//      rates enter the non-penetration condition as body velocity; the wake convects to t_n+1;
//   2. section loads at t_n (lift, drag, quarter-chord moment, free-wake effects included) are
//      turned into the blade frame, reduced to the beam elements (force and moment preserving)
//      and scaled by the load ramp;
//   3. each beam advances one BDF2 step to t_n+1 under them, with the bearing pitch at t_n+1;
//   4. the beams' states at t_n+1 set the deflections of every spanwise panel node.
// Steps 2 and 3 need nothing from the wake's convection in step 1, so on the GPU backend they run
// on the host while the particles move (RotorSolver::start_advance / finish_advance).
// Loads of t_n in the equations of t_n+1 lag the structure by one step: a staggered scheme,
// first order in the coupling. With discretisation.load_extrapolation: linear the beams step
// under 2 F_n - F_n-1 instead, the loads of t_n+1 to second order (the first step, with no loads
// before it, takes F_0; a jump of the loads, as at a trim update, is overshot once by its size).
// Measured on the reduced HART II blade pair, with the sections' pitch-rate moment off (the
// torsion mode then near neutral): the hover torsion mode's damping, less the BDF2 scheme's own,
// is -0.66 % at 2 and at 1 deg with it, and -0.88 / -0.82 % without
// (coupling_time_step_test.cpp); the tip flap's peak to peak at 20, 10, 5 and 2.5 deg steps
// converges from both sides, 58.2 / 57.7 / 55.5 / 54.6 mm with it and 45.9 / 50.4 / 51.7 /
// 52.8 mm without (trimmed, so the controls differ too): other first-order parts of the step are
// as large (not the panels' first-order dGamma/dt: a second-order one moved these by under 1 %).
// It amplifies load content near two steps a period up to
// three times, and at 20 deg steps it slows the decay of the transient; so it stays an option.
// The beams start from their steady solution under centrifugal loads. Gravity is left
// out (about 1e-4 of the centrifugal load on a model blade); the structural degrees of freedom
// handed to the panels are the full displacement (extension, lag, flap) and rotation (torsion
// and both bending slopes) of the reference line, with their rates.
//
// Wake before schedule.wake_start_revolution: particles are released and convected as usual but
// dropped once they leave a cube of two radii around the hub, one radius beyond the disc edge.
// The ramp and the structural transient need the inflow of the near wake and of the first
// tip-vortex passages; the older wake of that transient state carries no information about the
// periodic solution and would only cost time. The cut lies off the disc: a truncation by age (one
// revolution, as before) cuts the wake of a slow descent over the disc itself (in one revolution
// the HART II wake travels 1.9 m, less than the disc's diameter), where the blades would meet
// vortex lines that end in mid-air. From the start revolution on the wake grows freely (subject
// to the case's own pruning).
// With schedule.early_wake: prescribed, that early wake does not move itself either: its particles
// go with the free stream, Glauert's uniform momentum inflow of the last step's thrust
// (panel/momentum_inflow.hpp) and the blades' field, the rigid wake of classical rotor analysis
// (Landgrebe's). With schedule.early_wake_inflow: drees that inflow varies over the disc as
// Drees' linear fit does, more at the back than at the front (in edgewise flight kx > 1: an
// upwash at the front), held beyond a square round the disc (panel::hub_frame_inflow). Its
// gradient also turns the particles' strengths, as any velocity field the particles move in
// does through the stretching term. The blades still see all of it. Without the all-pairs sum the
// transient costs a small part of a free-wake step (on the HART II mesh at 1 deg steps some 150 000
// particles live in the cube), and at the start revolution the particles in the cube become the
// free wake's first part.
//
// Lag damping. The beam has no structural damping and the aerodynamic damping of lag is weak,
// so the first lag mode (below 1.5/rev on a soft-in-plane hingeless blade, 1.15/rev for the
// HART II blade) would ring through the whole schedule and no revolution would repeat the last.
// Real blades carry 1-3 % of critical structural damping in lag; the coupling adds an equivalent
// viscous lag force per unit length, -2 zeta omega_lag m v_lag (zeta = the case's
// rotor.structure.lag_damping_ratio, default 0.02; omega_lag the lowest lag-dominated rotating
// frequency of the beam at its steady state), from the velocity at the start of the step.
// Torsion the same way (rotor.structure.torsion_damping_ratio, default 0.02): a twisting moment
// -2 zeta omega_tors I11 times the elastic twist rate. The air damps torsion far more: the
// sections' non-circulatory pitch-rate moment about the quarter chord (Theodorsen; on by default,
// rotor.unsteady_pitching_moment, panel/section_loads.hpp) gives the HART II blade's torsion
// mode (5.9/rev) 15 % of critical in hover. Without it the coupled model leaves that mode slightly
// unstable through its returning wake (-0.6 %), and it grew at fine steps
// (coupling_time_step_test.cpp).
//
// Trim updates and checkpoints. A trim update changes the pitch controls of the panel solver in
// place (RotorSolver::set_pitch): strengths, near-wake strip, pending line, markers and particles
// are kept, so the next step continues the same solution under the new controls. A checkpoint
// holds the panel solver's step-to-step state (RotorSolverState) and the particles as they are,
// and the beams' replay log (their BDF2 history and Jacobian reuse are not reachable from here);
// a restart rebuilds both and continues the uninterrupted run bitwise.
#include <memory>
#include <vector>

#include "common/backend.hpp"
#include "common/case_model.hpp"
#include "common/particle_types.hpp"
#include "cpu/beam/blade_structure.hpp"
#include "cpu/coupling/blade_mapping.hpp"
#include "cpu/coupling/checkpoint.hpp"
#include "cpu/coupling/trim_controller.hpp"
#include "cpu/panel/rotor_solver.hpp"

namespace rw::coupling {

class AeroelasticSolver {
 public:
  // Lag and torsion damping from c.rotor.structure (see above; 0 switches either off).
  AeroelasticSolver(const Case& c, Backend backend);

  // One coupled time step (steps 1-4 above).
  void advance();
  // New pitch controls for the panels and the beams' bearing pitch, reached over the case's
  // operating.trim.move_revolutions from time() (at once without a trim target).
  void set_controls(const TrimControls& controls);

  int steps() const { return m_steps; }
  int steps_per_revolution() const { return m_per_rev; }
  double dt() const { return m_dt; }
  double time() const { return m_aero->time(); }                      // s, after the last step
  double load_time() const { return m_aero->load_time(); }            // s, of the last loads
  double azimuth(int blade) const { return m_aero->azimuth(blade); }  // rad, at load_time()
  // Load-ramp factor on the beam loads of step n: linear from 0 at t = 0 to 1 after
  // schedule.load_ramp_revolutions.
  double ramp_factor(int step) const;
  bool free_wake_active(int step) const;
  // The prescribed early wake's inflow from the last step's thrust (schedule.early_wake_inflow).
  particles::LinearFlow early_wake_inflow() const;
  TrimControls controls() const;
  double lag_frequency() const { return m_lag_omega; }          // rad/s, 0 with no damping
  double torsion_frequency() const { return m_torsion_omega; }  // rad/s, 0 with no damping
  // rad/s, the lowest mode mostly in flap, in rotation under the centrifugal load (the trim's
  // hub-moment estimate); 0 when the lowest eight modes have none.
  double flap_frequency() const { return m_flap_omega; }
  // Host time in the load transfer and the beam steps (s, summed over the run).
  double beam_seconds() const { return m_beam_s; }

  panel::RotorSolver& aero() { return *m_aero; }
  const panel::RotorSolver& aero() const { return *m_aero; }
  const beam::BladeStructure& beam(int blade) const { return m_beams[blade]; }
  const BladeFrames& frames() const { return m_frames; }
  // Deflections of blade b's spanwise nodes at time() (what the next panel solve uses).
  const std::vector<panel::StationDeflection>& deflections(int blade) const {
    return m_defl[blade];
  }
  TipDeflection tip(int blade) const { return tip_deflection(m_defl[blade].back(), m_frames); }
  // Beam element loads applied in the last step (after the ramp, extrapolation and damping), per
  // blade, and those transferred from the panels in it (after the ramp only).
  const std::vector<beam::DistributedLoad>& applied_loads(int blade) const {
    return m_applied[blade];
  }
  const std::vector<beam::DistributedLoad>& transferred_loads(int blade) const {
    return m_transferred[blade];
  }

  // Checkpoint of the coupled state at the current step (panel state and wake, beam history,
  // deflections, controls); restore() expects a solver freshly built from the same case. Not
  // const: reading the particles back goes through the engine's download.
  void save(Checkpoint& cp);
  void restore(const Checkpoint& cp);

 private:
  void set_beam_pitch(int blade, double t);
  void update_deflections(double t);
  std::vector<std::int32_t> layout() const;  // what a checkpoint must match
  // Structural damping of the lowest lag and torsion modes as equivalent viscous loads.
  void add_structural_damping(int blade, std::vector<beam::DistributedLoad>& loads) const;
  void beam_step(int blade, const std::vector<beam::DistributedLoad>& loads, double pitch);
  // The 12 load values per element of the replay log and the checkpoint (force and moment, dead
  // and follower): appended to `out`, and read back from `values` at k (advanced).
  static void append_load_values(std::vector<double>& out,
                                 const std::vector<beam::DistributedLoad>& loads);
  static std::vector<beam::DistributedLoad> load_values(const std::vector<double>& values,
                                                        std::size_t& k, int elements);
  double panel_pitch(int blade, double t, double* rate = nullptr) const;

  Case m_case;
  BladeFrames m_frames;
  int m_per_rev = 0, m_steps = 0;
  double m_dt = 0.0;
  double m_lag_damping = 0.0, m_lag_omega = 0.0;
  double m_torsion_damping = 0.0, m_torsion_omega = 0.0;
  double m_flap_omega = 0.0;
  double m_beam_s = 0.0;
  // Thrust of the last step (N): the momentum inflow of the prescribed early wake. Checkpointed,
  // since a restored panel solver has no loads yet.
  double m_last_thrust = 0.0;
  std::unique_ptr<panel::RotorSolver> m_aero;
  std::vector<beam::BladeStructure> m_beams;
  std::vector<std::vector<panel::StationDeflection>> m_defl;
  std::vector<std::vector<beam::DistributedLoad>> m_applied;
  // The last step's loads as transferred (ramped, not extrapolated, without damping): F_n-1 of
  // the next extrapolation. Checkpointed with the beams' replay log.
  std::vector<std::vector<beam::DistributedLoad>> m_transferred;
  // Replay log of the beams: per step and blade, the bearing pitch and 12 load values per
  // element. Replaying it from the steady start reproduces every beam bitwise (BDF2 history and
  // Jacobian reuse included) without reaching into the beam's internals.
  std::vector<double> m_beam_log;
};

}  // namespace rw::coupling
