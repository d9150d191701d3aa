#pragma once
// Driver of an aeroelastic (coupled) run: the AeroelasticSolver through the case's schedule
// (load ramp, structural transient, free wake, periodicity, trim, checkpoints) and the noise of
// the last revolution. Writes into out_dir:
//   loads.csv           section loads per output step, blade and station (as the rigid driver)
//   rotor.csv           rotor totals per step
//   tip_deflection.csv  tip flap (up), lag (towards rotation) and elastic torsion (nose up) per
//                       step and blade
//   trim.csv            trim history: controls flown each trim revolution and the response
//   checkpoint.rwcp     the last checkpoint (every schedule.checkpoint_every_revolutions)
//   noise/<group>/, noise/summary.json   when case.acoustics.enabled
// A restart (restart_from = a checkpoint file) continues the run from it; rows written before
// the checkpoint are carried over from out_dir's files (rewritten through a temporary and a
// rename), so the outputs read as one run. A restart into a folder that lacks one of the time
// histories is refused before anything is written (coupled_io.hpp: check_restart_folder).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "common/backend.hpp"
#include "common/case_model.hpp"
#include "cpu/acoustics/noise_output.hpp"
#include "cpu/coupling/trim_controller.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "cpu/panel/run_rigid.hpp"

namespace rw::coupling {

using ProgressCallback = panel::ProgressCallback;

// Where the time of a run went (s, summed over its steps). On the GPU backend the wake step runs
// on a worker thread while the host does the beam steps, so `particles` overlaps `beam`; the
// part of it not hidden is `wake_wait`.
struct CoupledRunTimings {
  panel::StepTimings panel;  // panel solver parts, particles (wake step) and wake_wait included
  double beam = 0.0;         // strip loads, load transfer, lag damper, beam steps
  double outputs = 0.0;      // CSV rows, acoustic sources, periodicity, trim, checkpoints
  double noise = 0.0;        // FW-H of the last revolution, maps and spectra
};

struct CoupledRunSummary {
  // Means over the last revolution.
  double ct = 0.0, cq = 0.0, cp = 0.0, thrust_N = 0.0, torque_N_m = 0.0, power_W = 0.0;
  double hub_force_N[3] = {0, 0, 0}, hub_moment_N_m[3] = {0, 0, 0};
  // Blade 0 tip: mean and peak-to-peak flap (m) and torsion (rad) over the last revolution.
  double tip_flap_mean_m = 0.0, tip_flap_p2p_m = 0.0, tip_torsion_mean_rad = 0.0;
  // Periodicity: relative change of the revolution signature (loads and deflections at fixed
  // azimuths) per revolution from the second on; periodic when the tolerance was met.
  std::vector<double> periodicity_changes;
  bool periodic = false;
  // Trim. A trim met in the prescribed early wake holds the controls (unless
  // operating.trim.free_wake_retrim_after is set), and the free wake moves the rotor off its
  // target: last_residual is the trim's scaled residual (TrimController::
  // scaled_residual, below 1: within tolerance) of the last revolution's means (NaN when no
  // revolution ended since the start or restart).
  bool trimmed = false;
  double last_residual = std::numeric_limits<double>::quiet_NaN();
  std::vector<TrimRecord> trim_history;
  TrimControls controls;
  int steps = 0, start_step = 0;  // start_step > 0 after a restart
  double revolutions = 0.0;
  std::size_t particles = 0;
  std::size_t crossings = 0;   // particles put back on their side of a blade, since the (re)start
  std::size_t merged = 0;      // particles removed by far-wake merging, since the (re)start
  int factorisations = 0;      // of the panel system, since the (re)start
  long solver_iterations = 0;  // GMRES iterations of the panel system (PanelSystem)
  std::vector<acoustics::NoiseSummary> noise;
  std::string noise_error;  // why the noise of the last revolution could not be computed, if so
  // Why a step diverged (the wake or the beams), if so: the run stops there, and everything
  // above describes it up to that step (means and noise of the last whole revolution).
  std::string divergence;
  double wall_s = 0.0;
  CoupledRunTimings timings;
};

CoupledRunSummary run_coupled(const Case& c, Backend backend, const std::filesystem::path& out_dir,
                              const ProgressCallback& progress = {},
                              const std::filesystem::path& restart_from = {});

}  // namespace rw::coupling
