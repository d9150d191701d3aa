// One unsteady time step of the rotor (DESIGN.md, data flow steps 1-6): kept apart from the
// steady solve because it drives the particle engine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/error.hpp"
#include "common/particle_stability.hpp"
#include "cpu/panel/rotor_solver.hpp"
#include "cpu/panel/surface_crossing.hpp"
#include "cpu/panel/wake_diagnosis.hpp"
#include "cpu/particles/wake_merging.hpp"

namespace rw::panel {
namespace {
using Clock = std::chrono::steady_clock;
// Core of the blade, strip and pending segments in the field on the particles, in local chords.
constexpr double kFieldCoreChords = 0.25;
// Distance from the surface of a particle put back after crossing a blade, in local panel chords:
// half a panel, about where the lattice's sharp collocation-point field gives way to the
// smooth field of the rings.
constexpr double kCrossingClearanceChords = 0.5;
// Steps between far-wake merging passes: one pass every 5 deg of rotation (a pass at most halves
// a filament, and the far wake moves little in 5 deg), every 10 steps without rotation.
int merge_interval(double dt, double omega) {
  constexpr double kPassEveryRadians = 5.0 * std::numbers::pi / 180.0;
  if (!(omega > 0.0)) return 10;
  return std::max(1, static_cast<int>(std::lround(kPassEveryRadians / (omega * dt))));
}
double seconds_since(Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}
// Adds the non-uniform part of a prescribed inflow (all but u0) at the points.
void add_inflow_gradient_part(const particles::LinearFlow& f, std::span<const Vec3> points,
                              std::span<Vec3> velocity) {
  particles::FlatLinearFlow<double> a = particles::flatten<double>(f);
  a.u0[0] = a.u0[1] = a.u0[2] = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double p[3] = {points[k].x, points[k].y, points[k].z};
    double u[3], g[9];
    particles::linear_flow_at(a, p, u, g);
    velocity[k] += Vec3{u[0], u[1], u[2]};
  }
}
}  // namespace

void RotorSolver::start_advance() {
  if (m_started) throw Error("RotorSolver::start_advance: the previous step is not finished");
  if (!m_engine) throw Error("RotorSolver::advance needs a particle engine for the free wake");
  if (!(m_dt > 0.0))
    throw InputError("time step: need omega > 0 and an azimuth step, or a time step");
  auto clock = Clock::now();
  const double t = m_time;
  const Vec3 u_inf = m_kinematics.free_stream();
  const bool prepared = m_next.ready && m_next.time == t;
  if (prepared) {
    m_surface.swap(m_next.surface);
    m_signature.swap(m_next.signature);
  } else {
    place_surfaces(t, m_surface, m_signature);
  }
  m_next.ready = false;
  for (int b = 0; b < blades(); ++b) m_near.place_strip(b, m_surface[b], u_inf, m_dt);

  // Release the near wake of the previous step into particles (strip strengths of t^{n-1}).
  if (m_near.has_markers()) {
    particles::ParticleArrays batch;
    for (int b = 0; b < blades(); ++b) {
      const SurfacePanels& s = m_surface[b];
      std::vector<double> te(s.ns);
      double strongest = 0.0;
      for (int j = 0; j < s.ns; ++j) {
        te[j] = m_gamma[static_cast<std::size_t>(b) * s.panels() + j * s.nc + s.nc - 1];
        strongest = std::max(strongest, std::abs(te[j]));
      }
      const particles::ParticleOptions& o = m_engine->options();
      const double floor = m_case.wake.step_limited_cores
                               ? particles::stable_core(strongest, m_dt, o.kernel, o.integrator)
                               : 0.0;
      m_near.release(b, s, te.data(), t, floor, batch);
    }
    for (std::size_t k = 0; k < batch.size(); ++k)
      m_strongest_release = std::max(m_strongest_release, norm(batch.alpha(k)));
    if (batch.size() > 0) m_engine->append(batch.view());
  }
  m_timings.geometry += seconds_since(clock);
  ensure_factorised(m_surface, m_near.strip_ends(), m_signature);  // made already when prepared
  m_timings.influence += seconds_since(clock);

  // Wake-induced velocity at the collocation points: particles plus pending lines.
  const std::vector<Vec3> pts = collocation_points();
  std::vector<Vec3> uw(pts.size()), upend(pts.size());
  if (m_engine->count() > 0) m_engine->induced_velocity(pts, uw);
  SegmentSet pending;
  m_near.add_pending(pending);
  if (pending.size() > 0) {
    m_kernels->segment_velocity(pending, pts, upend);
    for (std::size_t k = 0; k < pts.size(); ++k) uw[k] += upend[k];
  }
  m_timings.wake_on_blades += seconds_since(clock);
  std::vector<double> rhs(pts.size());
  std::size_t off = 0;
  for (const SurfacePanels& s : m_surface) {
    for (int p = 0; p < s.panels(); ++p)
      rhs[off + p] = -dot(u_inf + uw[off + p] - s.body_vel[p], s.normal[p]);
    off += s.panels();
  }
  m_gamma_prev = m_gamma.empty() ? std::vector<double>(pts.size(), 0.0) : m_gamma;
  const auto solve_start = Clock::now();
  m_system.solve(rhs, m_gamma);
  m_timings.solve += std::chrono::duration<double>(Clock::now() - solve_start).count();
  std::vector<double> dgdt(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) dgdt[k] = (m_gamma[k] - m_gamma_prev[k]) / m_dt;
  m_load_time = t;
  compute_loads(uw, dgdt);
  m_timings.solve_loads += seconds_since(clock);

  // Field on the particles during the step: blade rings, strips, pending lines. The blade and
  // strip segments carry a core of a quarter of the local chord (kFieldCoreChords): a particle
  // passing through a blade then sees a velocity gradient of at most ~Gamma / (c/4)^2, which the
  // explicit stretching step integrates stably at rotor time steps (with the particle's own,
  // smaller core the root-vortex particles that drift back through the disc blow up within two
  // revolutions at 12 deg collective). Rings, strips and pending lines of a strip share that core,
  // so that the segments which cancel in the sharp lattice (shared ring edges, trailing edge, strip
  // far edge against pending line) cancel in the field too; each such pair becomes one net segment
  // (merge_shared_edges), half the segments to sum per particle. The blade solution itself uses
  // sharp segments (influence matrix, collocation points); only the particle convection sees the
  // smoothed field.
  SegmentSet field;
  off = 0;
  for (int b = 0; b < blades(); ++b) {
    const SurfacePanels& s = m_surface[b];
    for (int p = 0; p < s.panels(); ++p) {
      const auto c = s.ring_corners(p);
      const double core = kFieldCoreChords * m_geometry.strip_chord(p / s.nc);
      field.add_ring(c[0], c[1], c[2], c[3], m_gamma[off + p], core);
    }
    for (int j = 0; j < s.ns; ++j) {
      const auto c = strip_corners(s.te, m_near.strip_end(b), j, s.sense);
      field.add_ring(c[0], c[1], c[2], c[3], m_gamma[off + j * s.nc + s.nc - 1],
                     kFieldCoreChords * m_geometry.strip_chord(j));
    }
    off += s.panels();
  }
  std::vector<double> strip_core(m_geometry.spanwise_panels());
  for (int j = 0; j < m_geometry.spanwise_panels(); ++j)
    strip_core[j] = kFieldCoreChords * m_geometry.strip_chord(j);
  m_near.add_pending(field, &strip_core);
  field = merge_shared_edges(field);
  m_kernels->set_field_segments(field);

  // Markers: the strip ends, convected with the local velocity over the step (forward Euler).
  m_near.start_markers_from_strip_ends();
  std::vector<Vec3> mk;
  for (const auto& line : m_near.markers()) mk.insert(mk.end(), line.begin(), line.end());
  // They move as the particles they become do: in a prescribed wake without the particles' field.
  const bool free_wake = !m_prescribed_inflow;
  const Vec3 transport = u_inf + (free_wake ? Vec3{} : m_prescribed_inflow->u0_m_s);
  std::vector<Vec3> um(mk.size()), us(mk.size());
  if (free_wake && m_engine->count() > 0) m_engine->induced_velocity(mk, um);
  if (m_inflow_field) add_inflow_gradient_part(*m_prescribed_inflow, mk, um);
  m_kernels->segment_velocity(field, mk, us);
  std::size_t k = 0;
  for (auto& line : m_near.markers())
    for (Vec3& x : line) {
      x += (transport + um[k] + us[k]) * m_dt;
      ++k;
    }
  m_timings.markers += seconds_since(clock);
  m_started = true;
  if (m_engine->count() == 0) return;
  // The wake step reads only the particles, the field segments uploaded above and its arguments;
  // the host may meanwhile read the loads and surfaces of this step.
  if (m_engine->backend() == Backend::cuda) {
    if (!m_worker) m_worker = std::make_unique<StepWorker>();
    m_worker->submit([this, t, transport, free_wake] { wake_step(t, transport, free_wake); });
  } else {
    wake_step(t, transport, free_wake);
  }
}

void RotorSolver::prepare_next_step() {
  const double t = m_started ? m_load_time + m_dt : m_time;
  auto clock = Clock::now();
  place_surfaces(t, m_next.surface, m_next.signature);
  const Vec3 u_inf = m_kinematics.free_stream();
  std::vector<std::vector<Vec3>> ends(blades());
  for (int b = 0; b < blades(); ++b) ends[b] = m_near.placed_strip(m_next.surface[b], u_inf, m_dt);
  m_timings.geometry += seconds_since(clock);
  ensure_factorised(m_next.surface, ends, m_next.signature);
  m_timings.influence += seconds_since(clock);
  m_next.time = t;
  m_next.ready = true;
}

void RotorSolver::wake_step(double t, const Vec3& transport, bool free_wake) {
  auto clock = Clock::now();
  auto part = clock;
  const bool push_out = m_case.wake.push_out_crossings;
  particles::ParticleArrays cloud;
  std::vector<Vec3> before;
  if (push_out) {
    m_engine->download(cloud);
    before.resize(cloud.size());
    for (std::size_t k = 0; k < cloud.size(); ++k) before[k] = cloud.position(k);
  }
  m_timings.crossings += seconds_since(part);
  // Relaxed every k-th step by 1 - (1 - f)^k: as much as k steps of f would. The engine relaxes
  // after the step's last stage, from the gradient that stage evaluates anyway; relaxation never
  // lengthens a strength, so d.max_alpha still bounds them.
  const WakeModel& w = m_case.wake;
  const bool relax = free_wake && w.relaxation > 0.0 && m_steps % w.relaxation_every_steps == 0;
  m_engine->set_relaxation(relax ? 1.0 - std::pow(1.0 - w.relaxation, w.relaxation_every_steps)
                                 : 0.0);
  const particles::ParticleDiagnostics d = m_engine->step(m_dt, t, transport);
  m_timings.engine_step += seconds_since(part);
  if (push_out) {
    m_engine->download(cloud);
    const CrossingCounts c =
        push_out_crossings(m_surface, m_dt, before, cloud, kCrossingClearanceChords);
    std::vector<Vec3f> moved(c.moved_index.size());
    for (std::size_t k = 0; k < moved.size(); ++k) {
      const std::uint32_t i = c.moved_index[k];
      moved[k] = {cloud.x[i], cloud.y[i], cloud.z[i]};
    }
    m_engine->move(c.moved_index, moved);
    m_crossings += c.moved;
  }
  m_timings.crossings += seconds_since(part);
  const double bound = m_case.wake.max_stretch;
  if (bound > 0.0 && m_strongest_release > 0.0 && d.max_alpha > bound * m_strongest_release) {
    m_timings.particles += seconds_since(clock);  // the failed step counts too
    if (!push_out) m_engine->download(cloud);
    char buf[640];
    std::snprintf(buf, sizeof buf,
                  "vortex-particle step from t = %.6g s: max |alpha| = %.3g m^3/s, %.4g times the "
                  "strongest particle released (bound %.4g): the wake is stretched beyond what it "
                  "resolves; enlarge the cores (wake.core_size_factor) or shorten the step. %s",
                  t, d.max_alpha, d.max_alpha / m_strongest_release, bound,
                  describe_strongest(cloud, m_surface, t + m_dt, m_kinematics.omega()).c_str());
    throw DivergenceError(buf);
  }
  if (w.prune_age > 0.0 || w.prune_radius > 0.0 || w.prune_min_strength > 0.0) {
    particles::PruneCriteria pc;
    if (w.prune_age > 0.0) pc.max_age_s = w.prune_age;
    if (w.prune_radius > 0.0) {
      pc.use_box = true;
      const double r = w.prune_radius;
      pc.keep_box = particles::Box{Vec3{-r, -r, -r}, Vec3{r, r, r}};
    }
    pc.min_alpha_m3_s = w.prune_min_strength;
    m_engine->prune(pc, t + m_dt);
  }
  if (w.merge_theta > 0.0 && m_steps % merge_interval(m_dt, m_kinematics.omega()) == 0) {
    m_engine->download(cloud);
    const particles::MergeCounts mc = particles::merge_far_wake(
        cloud, particles::MergeCriteria{Vec3{}, m_case.rotor.radius, w.merge_theta});
    if (mc.after < mc.before) {
      m_engine->clear();
      m_engine->append(cloud.view());
      m_merged += mc.before - mc.after;
    }
  }
  m_timings.prune_merge += seconds_since(part);
  m_timings.particles += seconds_since(clock);
}

void RotorSolver::finish_advance() {
  if (!m_started) throw Error("RotorSolver::finish_advance: no step was started");
  m_started = false;
  if (m_worker && m_worker->in_hand()) {
    auto clock = Clock::now();
    m_worker->wait();  // rethrows a DivergenceError of the wake step
    m_timings.wake_wait += seconds_since(clock);
  }
  m_time = m_load_time + m_dt;
  ++m_steps;
}

}  // namespace rw::panel
