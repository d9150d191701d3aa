#include "cpu/coupling/coupled_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "common/csv_writer.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/acoustics/medium.hpp"
#include "cpu/acoustics/noise_evaluator.hpp"
#include "cpu/coupling/acoustic_sources.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"
#include "cpu/coupling/aeroelastic_trim.hpp"
#include "cpu/coupling/coupled_io.hpp"
#include "cpu/coupling/periodicity_monitor.hpp"
#include "cpu/panel/rotor_vtk.hpp"

namespace rw::coupling {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kLoadColumns{
    "time_s",          "azimuth_deg", "blade", "r_over_R", "dL_dr_N_per_m", "dD_dr_N_per_m",
    "dM_dr_N_m_per_m", "Cn",          "Cm",    "Cn_M2",    "alpha_eff_deg", "Mach"};
const std::vector<std::string> kRotorColumns{"time_s",  "azimuth_deg", "thrust_N",  "torque_N_m",
                                             "power_W", "CT",          "CQ",        "CP",
                                             "Fx_N",    "Fy_N",        "Fz_N",      "Mx_N_m",
                                             "My_N_m",  "Mz_N_m",      "particles", "load_ramp"};
const std::vector<std::string> kTipColumns{"time_s", "azimuth_deg", "blade",
                                           "flap_m", "lag_m",       "torsion_deg"};
const std::vector<std::string> kTrimColumns{
    "time_s",   "iteration",       "collective_deg",   "cyclic_cos_deg", "cyclic_sin_deg",
    "thrust_N", "roll_moment_N_m", "pitch_moment_N_m", "scaled_residual"};

// A CSV writer for the run; after a restart it starts with the rows before `before_s`.
io::CsvWriter open_csv(const fs::path& path, const std::vector<std::string>& cols, bool restart,
                       double before_s) {
  if (restart) return restart_csv(path, cols, before_s);
  return io::CsvWriter(path.string(), cols);
}

}  // namespace

CoupledRunSummary run_coupled(const Case& c, Backend backend, const fs::path& out_dir,
                              const ProgressCallback& progress, const fs::path& restart_from) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!restart_from.empty()) check_restart_folder(out_dir);  // before anything is written
  fs::create_directories(out_dir);
  AeroelasticSolver s(c, backend);
  const int per_rev = s.steps_per_revolution();
  const int total = static_cast<int>(std::lround(c.schedule.revolutions * per_rev));
  const double R = c.rotor.radius, omega = c.operating.omega;
  const int nb = s.aero().blades();
  const bool acoustic = c.acoustics.enabled && !c.acoustics.observers.empty();
  const int cp_every = c.schedule.checkpoint_every_revolutions;
  const double chord = c.rotor.stations.chord.empty() ? 1.0 : c.rotor.stations.chord.back();
  const double q_ref = c.operating.density * std::pow(omega * R, 2) * chord * R;

  CoupledRunSummary sum;
  // Tolerance 0: every revolution runs; the changes are still reported.
  PeriodicityMonitor monitor(std::max(c.schedule.periodicity_tolerance, 0.0));
  std::optional<TrimController> trim;
  if (c.operating.trim) {
    const TrimTarget& t = *c.operating.trim;
    const Eigen::Matrix3d estimate = estimated_trim_jacobian(c, s.flap_frequency());
    // Secants correct the met Jacobian; the estimate is kept, secants read across unsettled
    // revolutions having taken the met one away from the rotor's own (trim_controller.hpp).
    RetrimPolicy retrim{t.free_wake_retrim_relaxation, t.free_wake_retrim_hold > 1, std::nullopt};
    if (t.free_wake_retrim_on_estimate) retrim = {t.free_wake_retrim_relaxation, false, estimate};
    trim.emplace(RotorResponse{t.thrust, t.roll_moment, t.pitch_moment},
                 TrimControls{c.operating.pitch.collective, c.operating.pitch.cyclic_cos,
                              c.operating.pitch.cyclic_sin},
                 estimate, t.tolerance, t.thrust * R, TrimController::kDefaultMaxStep, retrim);
  }
  std::vector<double> signatures, trim_responses;
  acoustics::SurfaceSourceHistory last_sources;

  const bool restart = !restart_from.empty();
  if (restart) {
    const Checkpoint cp = Checkpoint::read(restart_from.string());
    s.restore(cp);
    // The controller and the monitor are deterministic: feeding them the recorded revolutions
    // again restores their state exactly.
    trim_responses = cp.f64("trim_responses");
    for (std::size_t k = 0; trim && k + 2 < trim_responses.size(); k += 3)
      trim->update({trim_responses[k], trim_responses[k + 1], trim_responses[k + 2]});
    signatures = cp.f64("signatures");
    const std::size_t len = static_cast<std::size_t>(cp.scalar("signature_length"));
    for (std::size_t k = 0; len > 0 && k + len <= signatures.size(); k += len)
      monitor.add_revolution({signatures.begin() + k, signatures.begin() + k + len});
    last_sources = get_sources(cp);
    sum.start_step = s.steps();
  }
  const double t_restart = s.steps() * s.dt() - 0.5 * s.dt();
  io::CsvWriter loads = open_csv(out_dir / "loads.csv", kLoadColumns, restart, t_restart);
  io::CsvWriter rotor = open_csv(out_dir / "rotor.csv", kRotorColumns, restart, t_restart);
  io::CsvWriter tip = open_csv(out_dir / "tip_deflection.csv", kTipColumns, restart, t_restart);
  io::CsvWriter trim_csv = open_csv(out_dir / "trim.csv", kTrimColumns, restart, t_restart);

  std::vector<panel::RotorLoads> rev_loads;
  std::vector<double> sig, flap0, torsion0;
  std::unique_ptr<SurfaceSourceRecorder> recorder;
  if (acoustic) recorder = std::make_unique<SurfaceSourceRecorder>(s.aero());
  panel::RotorVtkSeries vtk(out_dir, c.outputs.vtk_every_steps,
                            restart ? std::optional<double>(t_restart) : std::nullopt);
  int step = s.steps();
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  double advance_s = 0.0;
  std::optional<panel::RotorLoads> last_mean;  // of the last whole revolution, if one ended
  const auto loop_start = Clock::now();
  for (; step < total; ++step) {
    std::vector<TipDeflection> tips(nb);
    for (int b = 0; b < nb; ++b) tips[b] = s.tip(b);  // at t_n, what this step's mesh uses
    const auto advance_start = Clock::now();
    try {
      s.advance();
    } catch (const DivergenceError& e) {
      advance_s += seconds_since(advance_start);
      sum.divergence = e.what();
      sum.divergence += vtk.write_snapshot("diverged", s.aero());
      break;
    }
    advance_s += seconds_since(advance_start);
    const panel::RotorSolver& a = s.aero();
    const panel::RotorLoads L = a.rotor_loads();
    const double t = s.load_time();
    rev_loads.push_back(L);
    rotor.append_row({t, to_deg(std::fmod(a.azimuth(0), 2.0 * pi)), L.thrust, L.torque, L.power,
                      L.ct, L.cq, L.cp, L.force.x, L.force.y, L.force.z, L.moment.x, L.moment.y,
                      L.moment.z, static_cast<double>(s.aero().wake()->count()),
                      s.ramp_factor(step)});
    std::vector<double> rows, tip_rows;
    for (int b = 0; b < nb; ++b) {
      const double psib = to_deg(std::fmod(a.azimuth(b), 2.0 * pi));
      for (const panel::SectionLoad& q : a.section_loads(b))
        rows.insert(rows.end(), {t, psib, double(b), q.r / R, q.dL_dr, q.dD_dr, q.dM_dr, q.cn, q.cm,
                                 q.cn_m2, to_deg(q.alpha_eff), q.mach});
      tip_rows.insert(tip_rows.end(), {t, psib, double(b), tips[b].flap_m, tips[b].lag_m,
                                       to_deg(tips[b].torsion_rad)});
    }
    if (c.outputs.loads_every_steps > 0 && step % c.outputs.loads_every_steps == 0)
      loads.append_rows(rows);
    tip.append_rows(tip_rows);
    // Signature of blade 0 at this azimuth: normal force per q_tip c R, tip flap and lag in
    // chords, tip torsion in rad (all of order 0.01 ... 1, so no part drowns the others).
    double fz = 0.0;
    for (const panel::SectionLoad& q : a.section_loads(0)) fz += q.force.z * q.width;
    sig.insert(sig.end(),
               {fz / q_ref, tips[0].flap_m / chord, tips[0].lag_m / chord, tips[0].torsion_rad});
    flap0.push_back(tips[0].flap_m);
    torsion0.push_back(tips[0].torsion_rad);
    if (recorder) recorder->record(a);
    vtk.maybe_write(step, s.aero());
    if (progress)
      progress(
          panel::RunProgress{step + 1, total, t, a.azimuth(0), L.ct, s.aero().wake()->count()});
    if ((step + 1) % per_rev != 0) continue;

    // End of a revolution: periodicity, trim, acoustic sources, checkpoint.
    const int rev = (step + 1) / per_rev;
    monitor.add_revolution(sig);
    signatures.insert(signatures.end(), sig.begin(), sig.end());
    const std::size_t sig_len = sig.size();
    const panel::RotorLoads mean = panel::mean_loads(rev_loads);
    panel::put_means(mean, sum);
    last_mean = mean;
    const auto [fmin, fmax] = std::minmax_element(flap0.begin(), flap0.end());
    sum.tip_flap_p2p_m = *fmax - *fmin;
    sum.tip_flap_mean_m = 0.0;
    sum.tip_torsion_mean_rad = 0.0;
    for (std::size_t k = 0; k < flap0.size(); ++k) {
      sum.tip_flap_mean_m += flap0[k] / flap0.size();
      sum.tip_torsion_mean_rad += torsion0[k] / flap0.size();
    }
    if (recorder) last_sources = recorder->last_period(per_rev);
    rev_loads.clear();
    sig.clear();
    flap0.clear();
    torsion0.clear();

    const bool ramp_done = s.ramp_factor(step + 1) >= 1.0;
    // No update after the last revolution: the summary's controls are those it flew.
    const bool done = step + 1 >= total;
    // Nor is the trim taken up again after the revolution before the last: the last revolution,
    // whose loads and noise are the results (the last whole one), would fly the move, and its
    // loads would not be periodic (a jump at the ends of the noise's period). This depends on
    // the revolutions planned: a restart that adds revolutions takes updates the shorter run
    // left out.
    const bool last_next = step + 1 + per_rev >= (total / per_rev) * per_rev;
    // Once trimmed, the controls are held; with operating.trim.free_wake_retrim_after set, from
    // that many revolutions of free wake on every revolution is checked against the target and
    // updated when off it (operating.trim.max_iterations counts the updates, not the checks).
    // Updates in a free wake still developing feed its transient into the controls. With
    // operating.trim.free_wake_retrim_hold, only every that many revolutions.
    const std::optional<double> after =
        trim ? c.operating.trim->free_wake_retrim_after : std::nullopt;
    // The first revolution checked ends at or after wake start + after (either may be a
    // fraction of a revolution); the hold counts whole revolutions from it.
    const int first_check =
        after ? static_cast<int>(std::ceil(c.schedule.wake_start_revolution + *after - 1e-9)) : 0;
    const int hold = trim ? c.operating.trim->free_wake_retrim_hold : 1;
    const bool retrim = after && s.free_wake_active(step) && !last_next && rev >= first_check &&
                        (rev - first_check) % hold == 0;
    const bool check = trim && (trim->met_once() ? retrim : !trim->converged());
    if (check && ramp_done && !done && trim->updates() < c.operating.trim->max_iterations) {
      const RotorResponse resp = response_of(mean);
      const TrimControls next = trim->update(resp);
      trim_responses.insert(trim_responses.end(),
                            {resp.thrust, resp.roll_moment, resp.pitch_moment});
      const TrimRecord& rec = trim->history().back();
      trim_csv.append_row({t, double(rec.iteration), to_deg(rec.controls.collective),
                           to_deg(rec.controls.cyclic_cos), to_deg(rec.controls.cyclic_sin),
                           resp.thrust, resp.roll_moment, resp.pitch_moment, rec.residual});
      if (!trim->converged()) s.set_controls(next);
    }
    const bool stop = c.schedule.periodicity_tolerance > 0.0 && monitor.periodic() && ramp_done &&
                      s.free_wake_active(step) && (!trim || trim->converged());
    if (cp_every > 0 && rev % cp_every == 0 && !done && !stop) {
      Checkpoint cp;
      s.save(cp);
      cp.put("trim_responses", std::span<const double>(trim_responses));
      cp.put("signatures", std::span<const double>(signatures));
      cp.put("signature_length", static_cast<double>(sig_len));
      if (acoustic) put_sources(cp, last_sources);
      cp.write((out_dir / "checkpoint.rwcp").string());
    }
    if (recorder) recorder = std::make_unique<SurfaceSourceRecorder>(s.aero());
    if (stop) {
      sum.periodic = true;
      ++step;
      break;
    }
  }
  sum.timings.outputs = seconds_since(loop_start) - advance_s;
  sum.periodicity_changes = monitor.changes();
  sum.periodic = sum.periodic || monitor.periodic();
  if (trim) {
    sum.trimmed = trim->converged();
    sum.trim_history = trim->history();
    if (last_mean) sum.last_residual = trim->scaled_residual(response_of(*last_mean));
  }
  sum.controls = s.controls();
  sum.steps = step;
  sum.revolutions = static_cast<double>(step) / per_rev;
  sum.particles = s.aero().wake()->count();
  sum.crossings = s.aero().crossings();
  sum.merged = s.aero().merged();
  sum.factorisations = s.aero().factorisations();
  sum.solver_iterations = s.aero().solver_iterations();
  // The aeroelastic results stand on their own: a failure of the noise step is reported with them.
  if (acoustic && last_sources.frames.size() == static_cast<std::size_t>(per_rev)) {
    const auto noise_start = Clock::now();
    try {
      sum.noise = write_case_noise(c, s.aero().kinematics().free_stream(), last_sources, out_dir);
    } catch (const std::exception& e) {
      sum.noise_error = e.what();
    }
    sum.timings.noise = seconds_since(noise_start);
  }
  sum.wall_s = seconds_since(t0);
  sum.timings.panel = s.aero().timings();
  sum.timings.beam = s.beam_seconds();
  return sum;
}

}  // namespace rw::coupling
