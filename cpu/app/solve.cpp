#include "solve.hpp"

#include <iostream>

#include <cmath>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/units.hpp"
#include "cpu/panel/run_rigid.hpp"

namespace rw::app {

namespace {

void write_rigid_summary(const panel::RigidRunSummary& r, nlohmann::json& s) {
  s["steps"] = r.steps;
  s["revolutions"] = r.revolutions;
  s["particles"] = r.particles;
  s["factorisations"] = r.factorisations;
  s["periodic"] = r.periodic;
  auto& h = s["results"];
  h["note"] = "means over the last revolution; rigid blades";
  h["CT"] = r.ct;
  h["CQ"] = r.cq;
  h["CP"] = r.cp;
  if (std::isfinite(r.figure_of_merit)) h["figure_of_merit"] = r.figure_of_merit;
  h["thrust_N"] = r.thrust_N;
  h["torque_N_m"] = r.torque_N_m;
  h["power_W"] = r.power_W;
  h["hub_force_N"] = {r.hub_force_N[0], r.hub_force_N[1], r.hub_force_N[2]};
  h["hub_moment_N_m"] = {r.hub_moment_N_m[0], r.hub_moment_N_m[1], r.hub_moment_N_m[2]};
  h["station_r_over_R"] = r.station_r_over_R;
  h["mean_lift_N_per_m"] = r.mean_lift_N_per_m;
}

}  // namespace

std::string solve(const LoadedCase& lc, Backend backend, RunDirectory& dir) {
  const Case& c = lc.data;
  if (c.elastic)
    throw Error(c.file.string() + ": elastic: the aeroelastic coupling of beam and panels is not "
                "part of this build yet; run with --set elastic=false for rigid blades");
  const double steps_per_rev = 2.0 * pi / c.discretisation.azimuth_step;
  Progress progress(long(std::lround(steps_per_rev * c.schedule.revolutions)), steps_per_rev,
                    std::cerr, Progress::stderr_is_terminal());
  const auto report = [&](const panel::RunProgress& p) { progress.update(p.step, p.particles); };
  const panel::RigidRunSummary r = panel::run_rigid(c, backend, dir.path(), report);
  progress.finish();
  write_rigid_summary(r, dir.summary());
  dir.log("CT " + std::to_string(r.ct) + ", CQ " + std::to_string(r.cq) + ", " +
          std::to_string(r.particles) + " particles after " + std::to_string(r.steps) + " steps");
  return "completed";
}

}  // namespace rw::app
