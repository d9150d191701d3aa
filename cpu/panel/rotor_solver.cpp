#include "cpu/panel/rotor_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::panel {

// The panels, the near-wake strip and the pending wake lines as the particle engine's external
// field (same backend as the engine: the kernels read the engine's arrays in place).
class RotorSolver::Field final : public particles::ExternalField {
 public:
  Field(PanelKernels& k, StepTimings& t) : m_k(k), m_t(t) {}
  void add_velocity(const particles::ParticleArraysView& p,
                    const particles::MutableVelocityView& out, bool want_gradient,
                    double /*time_s*/, void* stream) override {
    // Host wall time of the call (on the CUDA backend the launch is asynchronous: its time then
    // shows up in the engine's next synchronisation instead).
    const auto t0 = std::chrono::steady_clock::now();
    m_k.add_field_at_particles(p, out, want_gradient, stream);
    if (m_inflow) m_inflow->add_velocity(p, out, want_gradient, 0.0, stream);
    m_t.panel_field += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  // The non-uniform part of a prescribed wake's inflow (null: none).
  void set_inflow(particles::ExternalField* f) { m_inflow = f; }

 private:
  PanelKernels& m_k;
  StepTimings& m_t;
  particles::ExternalField* m_inflow = nullptr;
};

RotorLoads mean_loads(std::span<const RotorLoads> steps) {
  RotorLoads m;
  const double n = static_cast<double>(std::max<std::size_t>(steps.size(), 1));
  for (const RotorLoads& L : steps) {
    m.force += L.force / n;
    m.moment += L.moment / n;
    m.thrust += L.thrust / n;
    m.torque += L.torque / n;
    m.power += L.power / n;
    m.ct += L.ct / n;
    m.cq += L.cq / n;
    m.cp += L.cp / n;
  }
  return m;
}

RotorLoads rotor_totals(const std::vector<std::vector<SectionLoad>>& sections, const Case& c) {
  RotorLoads r;
  for (const auto& blade : sections)
    for (const SectionLoad& s : blade) {
      r.force += s.force * s.width;
      r.moment += (cross(s.position, s.force) + s.moment) * s.width;
    }
  const double sense = c.rotor.clockwise ? -1.0 : 1.0;
  const double omega = c.operating.omega, R = c.rotor.radius, rho = c.operating.density;
  r.thrust = r.force.z;
  // The shaft supplies the torque that balances the aerodynamic moment about the rotation axis.
  r.torque = -sense * r.moment.z;
  r.power = r.torque * omega;
  const double ref = rho * pi * R * R * (omega * R) * (omega * R);
  if (ref > 0.0) {
    r.ct = r.thrust / ref;
    r.cq = r.torque / (ref * R);
    r.cp = r.power / (ref * omega * R);
  }
  return r;
}

RotorSolver::RotorSolver(const Case& c, std::unique_ptr<PanelKernels> kernels,
                         std::unique_ptr<particles::ParticleEngine> engine,
                         std::unique_ptr<SectionPolars> polars, SolverOptions options)
    : m_case(c),
      m_options(options),
      m_geometry(c.rotor, c.discretisation),
      m_kinematics(c, options.initial_azimuth),
      m_kernels(std::move(kernels)),
      m_engine(std::move(engine)),
      m_polars(std::move(polars)),
      m_near(std::max(c.rotor.blades, 1), c.discretisation.spanwise_panels, c.wake.near_wake_length,
             c.wake.core_size_factor, c.wake.max_shed_particles_per_edge) {
  m_system.set_reuse(options.reuse_factorisation);
  if (c.wake.summation == Summation::tree) m_kernels->set_far_field_theta(c.wake.tree_theta);
  const int nb = std::max(c.rotor.blades, 1);
  if (options.time_step > 0.0) {
    m_dt = options.time_step;
  } else if (c.operating.omega > 0.0 && c.discretisation.azimuth_step > 0.0) {
    m_dt = c.discretisation.azimuth_step / c.operating.omega;
  }
  if (c.discretisation.chordwise_panels < 1 || c.discretisation.spanwise_panels < 1)
    throw InputError("discretisation: need at least one chordwise and one spanwise panel");
  m_deflections.assign(nb, {});
  m_surface.resize(nb);
  m_dp.assign(nb, {});
  m_sections.assign(nb, {});
  m_field = std::make_unique<Field>(*m_kernels, m_timings);
  if (m_engine) m_engine->set_external_field(m_field.get());
}

RotorSolver::~RotorSolver() {
  if (m_engine) m_engine->set_external_field(nullptr);
}

void RotorSolver::set_prescribed_transport(std::optional<particles::LinearFlow> inflow) {
  if (m_started) throw Error("RotorSolver::set_prescribed_transport: a step is in flight");
  m_prescribed_inflow = inflow;
  m_inflow_field.reset();
  const bool uniform = !inflow || inflow->gradient_1_s == decltype(inflow->gradient_1_s){};
  if (!uniform && m_engine) {
    // The uniform part travels as the step's free stream; the field adds the rest.
    particles::LinearFlow rest = *inflow;
    rest.u0_m_s = Vec3{};
    m_inflow_field = particles::make_linear_field(m_engine->backend(), rest);
  }
  m_field->set_inflow(m_inflow_field.get());
  if (m_engine) m_engine->set_mutual_induction(!inflow);
}

void RotorSolver::set_deflections(int blade, std::span<const StationDeflection> d) {
  if (!d.empty() && static_cast<int>(d.size()) != m_geometry.spanwise_panels() + 1)
    throw Error("set_deflections: expected one deflection per spanwise node (" +
                std::to_string(m_geometry.spanwise_panels() + 1) + ")");
  m_deflections.at(blade).assign(d.begin(), d.end());
  m_next.ready = false;
}

std::span<const double> RotorSolver::gamma(int blade) const {
  const int np = m_surface[blade].panels();
  return {m_gamma.data() + static_cast<std::size_t>(blade) * np, static_cast<std::size_t>(np)};
}

void RotorSolver::place_surfaces(double t, std::vector<SurfacePanels>& surface,
                                 std::vector<double>& signature) const {
  // Blade frame -> hub frame; body velocity = rotation + (pitch rate, elastic) motion in B.
  const Vec3 omega = m_kinematics.omega_vector();
  signature.clear();
  surface.resize(blades());
  std::vector<Vec3> xb, vb;
  for (int b = 0; b < blades(); ++b) {
    const double psi = m_kinematics.azimuth(b, t);
    m_geometry.build(m_kinematics.pitch(psi, t), m_kinematics.pitch_rate(psi, t), m_deflections[b],
                     xb, vb);
    std::vector<Vec3> xh(xb.size()), vh(xb.size());
    for (std::size_t k = 0; k < xb.size(); ++k) {
      xh[k] = m_kinematics.to_hub(xb[k], psi);
      vh[k] = m_kinematics.to_hub(vb[k], psi) + cross(omega, xh[k]);
      signature.insert(signature.end(), {xb[k].x, xb[k].y, xb[k].z});
    }
    build_surface_panels(xh, vh, m_geometry.chordwise_panels(), m_geometry.spanwise_panels(),
                         m_geometry.sense(), surface[b]);
  }
}

void RotorSolver::ensure_factorised(const std::vector<SurfacePanels>& surface,
                                    const std::vector<std::vector<Vec3>>& strip_end,
                                    const std::vector<double>& geometry_signature) {
  // The strip far edges enter the matrix: add their offsets from the trailing edge, measured in
  // the blade frame (lengths and the chordwise direction), to the signature.
  std::vector<double> signature = geometry_signature;
  for (int b = 0; b < blades(); ++b)
    for (std::size_t j = 0; j < strip_end[b].size(); ++j)
      signature.push_back(norm(strip_end[b][j] - surface[b].te[j]));
  bool same = m_system.ready() && signature.size() == m_factored_signature.size();
  const double tol = 1e-12 * std::max(m_case.rotor.radius, 1.0);
  for (std::size_t k = 0; same && k < signature.size(); ++k)
    same = std::abs(signature[k] - m_factored_signature[k]) <= tol;
  if (same) return;
  const double kernel_before = m_system.kernel_seconds();
  m_system.assemble(*m_kernels, surface, strip_end, m_options.lattice_core * m_case.rotor.radius);
  m_timings.matrix_kernel += m_system.kernel_seconds() - kernel_before;
  m_factored_signature = std::move(signature);
}

std::vector<Vec3> RotorSolver::collocation_points() const {
  std::vector<Vec3> pts;
  for (const SurfacePanels& s : m_surface) pts.insert(pts.end(), s.colloc.begin(), s.colloc.end());
  return pts;
}

void RotorSolver::compute_loads(const std::vector<Vec3>& wake_velocity,
                                const std::vector<double>& dgdt) {
  // Velocity of the strips (implicit part of the wake) at the collocation points, for Q.
  SegmentSet strips;
  for (int b = 0; b < blades(); ++b) {
    const SurfacePanels& s = m_surface[b];
    const double* g = m_gamma.data() + static_cast<std::size_t>(b) * s.panels();
    for (int j = 0; j < s.ns; ++j) {
      const auto c = strip_corners(s.te, m_near.strip_end(b), j, s.sense);
      strips.add_ring(c[0], c[1], c[2], c[3], g[j * s.nc + s.nc - 1], 0.0);
    }
  }
  const std::vector<Vec3> pts = collocation_points();
  std::vector<Vec3> ustrip(pts.size());
  m_kernels->segment_velocity(strips, pts, ustrip);
  const Vec3 u_inf = m_kinematics.free_stream();
  SectionConditions flow;
  flow.free_stream = u_inf;
  flow.blade_frame_omega = m_kinematics.omega_vector();
  flow.density = m_case.operating.density;
  flow.speed_of_sound = m_case.operating.speed_of_sound;
  flow.unsteady_moment = m_case.rotor.unsteady_moment;
  std::size_t off = 0;
  std::vector<Vec3> first_moment;
  for (int b = 0; b < blades(); ++b) {
    const SurfacePanels& s = m_surface[b];
    std::vector<Vec3> q(s.panels());
    for (int p = 0; p < s.panels(); ++p)
      q[p] = u_inf + wake_velocity[off + p] + ustrip[off + p] - s.body_vel[p];
    pressure_jumps(s, m_gamma.data() + off, dgdt.data() + off, q.data(), m_case.operating.density,
                   m_dp[b], first_moment);
    panel::section_loads(s, m_geometry, m_dp[b], first_moment, m_gamma.data() + off, flow,
                         m_polars.get(), m_sections[b]);
    off += s.panels();
  }
}

void RotorSolver::solve_steady(double wake_length_m) {
  const Vec3 u_inf = m_kinematics.free_stream();
  m_next.ready = false;
  place_surfaces(m_time, m_surface, m_signature);
  for (int b = 0; b < blades(); ++b) {
    const SurfacePanels& s = m_surface[b];
    // Straight wake along the mean relative flow at the trailing edge (K&P sec. 12.3).
    Vec3 rel{};
    for (const Vec3& v : s.te_vel) rel += u_inf - v;
    m_near.place_straight(b, s, rel, wake_length_m);
  }
  ensure_factorised(m_surface, m_near.strip_ends(), m_signature);
  const std::vector<Vec3> pts = collocation_points();
  std::vector<double> rhs(pts.size());
  std::size_t off = 0;
  for (const SurfacePanels& s : m_surface) {
    for (int p = 0; p < s.panels(); ++p) rhs[off + p] = -dot(u_inf - s.body_vel[p], s.normal[p]);
    off += s.panels();
  }
  m_system.solve(rhs, m_gamma);
  m_gamma_prev = m_gamma;
  m_load_time = m_time;
  compute_loads(std::vector<Vec3>(pts.size()), std::vector<double>(pts.size(), 0.0));
}

}  // namespace rw::panel

namespace rw::panel {

void RotorSolver::set_pitch(const PitchControl& pitch, double move_s) {
  m_next.ready = false;
  m_case.operating.pitch = pitch;
  m_kinematics.move_controls(pitch, m_time, move_s);
}

RotorSolverState RotorSolver::state() const {
  RotorSolverState s;
  s.time = m_time;
  s.load_time = m_load_time;
  s.steps = m_steps;
  s.gamma = m_gamma;
  s.gamma_prev = m_gamma_prev;
  s.has_markers = m_near.has_markers();
  s.control_move = m_kinematics.control_move();
  s.strongest_release = m_strongest_release;
  for (int b = 0; b < blades(); ++b) {
    const auto& e = m_near.strip_end(b);
    s.strip_end.insert(s.strip_end.end(), e.begin(), e.end());
  }
  NearWake near = m_near;  // markers() is the stepping interface: read them from a copy
  if (s.has_markers)
    for (const auto& line : near.markers())
      s.markers.insert(s.markers.end(), line.begin(), line.end());
  return s;
}

void RotorSolver::set_state(const RotorSolverState& s) {
  if (m_steps != 0) throw Error("RotorSolver::set_state: needs a solver that has not stepped");
  const int ns = m_geometry.spanwise_panels(), nc = m_geometry.chordwise_panels();
  const std::size_t nodes = static_cast<std::size_t>(blades()) * (ns + 1);
  const std::size_t rings = static_cast<std::size_t>(blades()) * nc * ns;
  if (s.strip_end.size() != nodes || (s.has_markers && s.markers.size() != nodes) ||
      (!s.gamma.empty() && s.gamma.size() != rings) ||
      (!s.gamma_prev.empty() && s.gamma_prev.size() != rings))
    throw InputError("rotor solver state: array sizes do not match the blades and panels");
  m_time = s.time;
  m_load_time = s.load_time;
  m_steps = s.steps;
  m_gamma = s.gamma;
  m_gamma_prev = s.gamma_prev;
  m_kinematics.resume_control_move(s.control_move);
  m_strongest_release = s.strongest_release;
  if (!s.has_markers) return;
  // The near wake is rebuilt through its own interface, which offers no setter: a strip of zero
  // length on the saved far edges puts them back exactly (x + 0 = x); a release on them leaves the
  // pending line of the last step (the far edges with the trailing-edge strengths of gamma_prev,
  // zero before any release, as in a fresh solver) and particles that are thrown away (the real
  // ones came with the last release); then the markers are overwritten with the saved ones.
  SurfacePanels te;
  te.ns = ns;
  te.nc = nc;
  te.sense = m_geometry.sense();
  const bool pending = s.steps >= 2 && s.gamma_prev.size() == rings;
  for (int b = 0; b < blades(); ++b) {
    te.te.assign(s.strip_end.begin() + b * (ns + 1), s.strip_end.begin() + (b + 1) * (ns + 1));
    m_near.place_straight(b, te, Vec3{1.0, 0.0, 0.0}, 0.0);
  }
  m_near.start_markers_from_strip_ends();
  particles::ParticleArrays discarded;
  for (int b = 0; b < blades(); ++b) {
    te.te = m_near.strip_end(b);
    std::vector<double> g(ns, 0.0);
    for (int j = 0; pending && j < ns; ++j)
      g[j] = s.gamma_prev[static_cast<std::size_t>(b) * nc * ns + j * nc + nc - 1];
    m_near.release(b, te, g.data(), s.time, 0.0, discarded);
  }
  std::size_t k = 0;
  for (auto& line : m_near.markers())
    for (Vec3& x : line) x = s.markers[k++];
}

}  // namespace rw::panel
