#include "solve.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "common/error.hpp"
#include "common/plot_script.hpp"
#include "common/progress.hpp"
#include "common/units.hpp"
#include "cpu/coupling/acoustic_sources.hpp"
#include "cpu/coupling/coupled_run.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "cpu/panel/run_rigid.hpp"

namespace rw::app {

namespace {

// Rotor totals shared by the rigid and the coupled summaries.
void put_totals(nlohmann::json& h, double thrust, double torque, double power, const double* force,
                const double* moment) {
  h["thrust_N"] = thrust;
  h["torque_N_m"] = torque;
  h["power_W"] = power;
  h["hub_force_N"] = {force[0], force[1], force[2]};
  h["hub_moment_N_m"] = {moment[0], moment[1], moment[2]};
}

// The rotor solver's step timings (s, summed over the run) and the wall time.
void put_step_timings(nlohmann::json& s, const panel::StepTimings& p, double wall_s) {
  s["timings_s"] = {{"note", "summed over the run"},
                    {"panel_geometry", p.geometry},
                    {"influence_matrix_and_lu", p.influence},
                    {"influence_kernel", p.matrix_kernel},
                    {"wake_on_blades", p.wake_on_blades},
                    {"solve_and_loads", p.solve_loads},
                    {"panel_solve", p.solve},
                    {"markers_and_field", p.markers},
                    {"particles", p.particles},
                    {"particles_parts",
                     {{"engine_step", p.engine_step},
                      {"blade_crossings", p.crossings},
                      {"prune_and_merge", p.prune_merge}}},
                    {"wake_wait", p.wake_wait},
                    {"wall", wall_s}};
}

void write_rigid_summary(const panel::RigidRunSummary& r, nlohmann::json& s) {
  put_step_timings(s, r.timings, r.wall_s);
  s["steps"] = r.steps;
  s["revolutions"] = r.revolutions;
  s["particles"] = r.particles;
  s["particles_put_back"] = r.crossings;
  s["particles_merged"] = r.merged;
  s["factorisations"] = r.factorisations;
  s["solver_iterations"] = r.solver_iterations;
  s["periodic"] = r.periodic;
  auto& h = s["results"];
  h["note"] = "means over the last revolution; rigid blades";
  h["CT"] = r.ct;
  h["CQ"] = r.cq;
  h["CP"] = r.cp;
  if (std::isfinite(r.figure_of_merit)) h["figure_of_merit"] = r.figure_of_merit;
  put_totals(h, r.thrust_N, r.torque_N_m, r.power_W, r.hub_force_N, r.hub_moment_N_m);
  h["station_r_over_R"] = r.station_r_over_R;
  h["mean_lift_N_per_m"] = r.mean_lift_N_per_m;
}

void write_coupled_summary(const coupling::CoupledRunSummary& r, nlohmann::json& s) {
  s["steps"] = r.steps;
  s["start_step"] = r.start_step;
  s["revolutions"] = r.revolutions;
  s["particles"] = r.particles;
  s["particles_put_back"] = r.crossings;
  s["particles_merged"] = r.merged;
  s["factorisations"] = r.factorisations;
  s["solver_iterations"] = r.solver_iterations;
  s["periodic"] = r.periodic;
  s["periodicity_changes"] = r.periodicity_changes;
  auto& h = s["results"];
  h["note"] = "means over the last revolution; elastic blades (beam coupled every step)";
  h["CT"] = r.ct;
  h["CQ"] = r.cq;
  h["CP"] = r.cp;
  put_totals(h, r.thrust_N, r.torque_N_m, r.power_W, r.hub_force_N, r.hub_moment_N_m);
  h["tip_flap_mean_m"] = r.tip_flap_mean_m;
  h["tip_flap_peak_to_peak_m"] = r.tip_flap_p2p_m;
  h["tip_torsion_mean_deg"] = r.tip_torsion_mean_rad / deg;
  h["trimmed"] = r.trimmed;
  if (std::isfinite(r.last_residual)) h["trim_residual_last_revolution"] = r.last_residual;
  h["controls_deg"] = {{"collective", r.controls.collective / deg},
                       {"cyclic_cos", r.controls.cyclic_cos / deg},
                       {"cyclic_sin", r.controls.cyclic_sin / deg}};
  for (const auto& n : r.noise) {
    nlohmann::json j;
    acoustics::to_json(j, n);
    h["noise"].push_back(j);
  }
  const coupling::CoupledRunTimings& t = r.timings;
  put_step_timings(s, t.panel, r.wall_s);
  s["timings_s"]["note"] =
      "summed over the run; particles runs beside beam on the GPU backend, wake_wait is the part "
      "of it the host waited for";
  s["timings_s"]["beam"] = t.beam;
  s["timings_s"]["outputs_and_sources"] = t.outputs;
  s["timings_s"]["noise"] = t.noise;
}

// Band levels above the resolved harmonics are missing, not small: said in the log, where a user
// looks first (summary.json carries the same flag).
void log_noise(RunDirectory& dir, const std::vector<acoustics::NoiseSummary>& groups) {
  for (const acoustics::NoiseSummary& n : groups)
    if (n.bpf_harmonics_resolved < acoustics::kBvisplHighestHarmonic)
      dir.log("acoustics: group '" + n.group + "': blade-passage harmonics resolved up to " +
              std::to_string(n.bpf_harmonics_resolved) + " only, so BVISPL (harmonics 6-" +
              std::to_string(acoustics::kBvisplHighestHarmonic) +
              ") is truncated; a smaller azimuth step (and acoustics.samples_per_revolution) "
              "resolves it");
}

// Whether the last revolution, the one the results describe, is trimmed: the trim may have been
// met in a revolution the free wake has since moved away from.
void log_trim(RunDirectory& dir, const coupling::CoupledRunSummary& r, const TrimTarget& target) {
  const int updates = coupling::updates_in(r.trim_history);
  const bool met = updates < static_cast<int>(r.trim_history.size());
  char line[400];
  if (r.last_residual < 1.0)
    std::snprintf(line, sizeof line,
                  "trim: %d updates; the last revolution within the tolerance (scaled residual "
                  "%.2f)",
                  updates, r.last_residual);
  else
    std::snprintf(line, sizeof line,
                  "trim: %d updates (%s); the last revolution is outside the tolerance (scaled "
                  "residual %.2f): thrust %.0f N (target %.0f), hub roll / pitch moments %.0f / "
                  "%.0f N m (target %.0f / %.0f)",
                  updates, met ? "met before it" : "never met", r.last_residual, r.thrust_N,
                  target.thrust, r.hub_moment_N_m[0], r.hub_moment_N_m[1], target.roll_moment,
                  target.pitch_moment);
  dir.log(line);
}

}  // namespace

std::string solve(const LoadedCase& lc, Backend backend, RunDirectory& dir,
                  const std::filesystem::path& restart_from) {
  const Case& c = lc.data;
  const int steps_per_rev = steps_per_revolution(c.discretisation);
  Progress progress(long(std::lround(steps_per_rev * c.schedule.revolutions)), steps_per_rev,
                    std::cerr, Progress::stderr_is_terminal());
  const auto report = [&](const panel::RunProgress& p) { progress.update(p.step, p.particles); };
  if (c.elastic) {
    const coupling::CoupledRunSummary r =
        coupling::run_coupled(c, backend, dir.path(), report, restart_from);
    progress.finish();
    write_coupled_summary(r, dir.summary());
    log_noise(dir, r.noise);
    if (c.operating.trim && std::isfinite(r.last_residual)) log_trim(dir, r, *c.operating.trim);
    if (c.outputs.plots) {
      run_plot_script("plot_loads.py", dir.path());
      run_plot_script("plot_coupled.py", dir.path());
    }
    dir.log("CT " + std::to_string(r.ct) + ", tip flap " + std::to_string(r.tip_flap_mean_m) +
            " m, periodic " + (r.periodic ? "yes" : "no") + ", " + std::to_string(r.particles) +
            " particles after " + std::to_string(r.steps) + " steps");
    const coupling::CoupledRunTimings& t = r.timings;
    const double panel_s = t.panel.total() - t.panel.particles;
    char line[320];
    std::snprintf(line, sizeof line,
                  "time: panel %.1f s (influence and LU %.1f, its kernel %.1f; solve %.1f), "
                  "particles %.1f s (host waited %.1f), beam %.1f s, outputs %.1f s, noise %.1f s, "
                  "wall %.1f s",
                  panel_s, t.panel.influence, t.panel.matrix_kernel, t.panel.solve,
                  t.panel.particles, t.panel.wake_wait, t.beam, t.outputs, t.noise, r.wall_s);
    dir.log(line);
    // The summary above is kept; the run still counts as failed.
    if (!r.divergence.empty()) throw DivergenceError(r.divergence);
    if (!r.noise_error.empty()) throw Error("acoustics: " + r.noise_error);
    return "completed";
  }
  // Acoustic sources of the last revolution, recorded as the rigid run goes.
  const int per_rev = steps_per_rev;
  std::unique_ptr<coupling::SurfaceSourceRecorder> recorder;
  Vec3 free_stream;
  const auto record = [&](const panel::RotorSolver& s) {
    if (!recorder) recorder = std::make_unique<coupling::SurfaceSourceRecorder>(s, per_rev);
    free_stream = s.kinematics().free_stream();
    recorder->record(s);
  };
  const panel::RigidRunSummary r =
      panel::run_rigid(c, backend, dir.path(), report,
                       c.acoustics.enabled ? panel::StepObserver(record) : panel::StepObserver());
  progress.finish();
  write_rigid_summary(r, dir.summary());
  if (c.outputs.plots) run_plot_script("plot_loads.py", dir.path());
  // The summary and the outputs up to the failed step are kept; the run still counts as failed.
  if (!r.divergence.empty()) throw DivergenceError(r.divergence);
  if (c.acoustics.enabled) {
    dir.log("acoustics: Farassat 1A thickness and loading noise of the last revolution");
    const auto noise =
        coupling::write_case_noise(c, free_stream, recorder->last_period(per_rev), dir.path());
    log_noise(dir, noise);
    for (const auto& n : noise) {
      nlohmann::json j;
      acoustics::to_json(j, n);
      dir.summary()["results"]["noise"].push_back(j);
    }
  }
  dir.log("CT " + std::to_string(r.ct) + ", CQ " + std::to_string(r.cq) + ", " +
          std::to_string(r.particles) + " particles after " + std::to_string(r.steps) + " steps");
  return "completed";
}

}  // namespace rw::app
