#include "cpu/coupling/aeroelastic_solver.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "common/error.hpp"
#include "common/units.hpp"
#include "cpu/panel/momentum_inflow.hpp"

namespace rw::coupling {
namespace {

// 2 x_n - x_n-1 per load component: the loads of t_n+1 to second order in the step.
std::vector<beam::DistributedLoad> extrapolated(const std::vector<beam::DistributedLoad>& now,
                                                const std::vector<beam::DistributedLoad>& before) {
  std::vector<beam::DistributedLoad> out = now;
  for (std::size_t i = 0; i < out.size(); ++i)
    for (auto v : beam::kLoadVectors)
      for (int k = 0; k < 3; ++k) (out[i].*v)[k] = 2.0 * (now[i].*v)[k] - (before[i].*v)[k];
  return out;
}

}  // namespace

AeroelasticSolver::AeroelasticSolver(const Case& c, Backend backend)
    : m_case(c),
      m_frames{c.rotor.clockwise ? -1 : 1, c.rotor.precone},
      m_lag_damping(c.rotor.structure ? c.rotor.structure->lag_damping_ratio : 0.0),
      m_torsion_damping(c.rotor.structure ? c.rotor.structure->torsion_damping_ratio : 0.0) {
  if (!(c.operating.omega > 0.0) || !(c.discretisation.azimuth_step > 0.0))
    throw InputError("coupled run: needs omega > 0 and an azimuth step > 0");
  m_per_rev = static_cast<int>(std::lround(2.0 * pi / c.discretisation.azimuth_step));
  m_aero = std::make_unique<panel::RotorSolver>(m_case, backend);
  m_dt = m_aero->dt();
  const beam::BeamModel model = beam_model(c);
  const int nb = m_aero->blades();
  for (int b = 0; b < nb; ++b) {
    m_beams.emplace_back(model);
    set_beam_pitch(b, 0.0);
    // Steady state under centrifugal loads (no aerodynamic load: the ramp starts from zero),
    // raised in a few load steps for the geometric nonlinearity.
    m_beams[b].steady(4);
  }
  for (const beam::BeamMode& mode : m_beams.front().modes(8)) {
    if (!(mode.frequency > 0.0)) continue;
    if (m_flap_omega == 0.0 && mode.flap_share > 0.5) m_flap_omega = mode.frequency;
    if (m_lag_damping > 0.0 && m_lag_omega == 0.0 && mode.lag_share > 0.5)
      m_lag_omega = mode.frequency;
    if (m_torsion_damping > 0.0 && m_torsion_omega == 0.0 && mode.torsion_share > 0.5)
      m_torsion_omega = mode.frequency;
  }
  m_defl.assign(nb, {});
  m_applied.assign(nb, {});
  m_transferred.assign(nb, {});
  update_deflections(0.0);
}

double AeroelasticSolver::panel_pitch(int blade, double t, double* rate) const {
  const panel::RotorKinematics& kin = m_aero->kinematics();
  const double psi = kin.azimuth(blade, t);
  if (rate) *rate = kin.pitch_rate(psi, t);
  return kin.pitch(psi, t);
}

void AeroelasticSolver::set_beam_pitch(int blade, double t) {
  m_beams[blade].set_pitch(m_frames.beam_angle(panel_pitch(blade, t)));
}

void AeroelasticSolver::update_deflections(double t) {
  const std::vector<double>& r = m_aero->node_radius();
  for (int b = 0; b < m_aero->blades(); ++b) {
    double rate = 0.0;
    const double theta = panel_pitch(b, t, &rate);
    m_defl[b].resize(r.size());
    for (std::size_t j = 0; j < r.size(); ++j)
      m_defl[b][j] = station_deflection(m_beams[b], m_frames, r[j], theta, rate);
    m_aero->set_deflections(b, m_defl[b]);
  }
}

double AeroelasticSolver::ramp_factor(int step) const {
  const double revs = m_case.schedule.load_ramp_revolutions;
  if (!(revs > 0.0)) return 1.0;
  return std::min(1.0, step / (revs * m_per_rev));
}

bool AeroelasticSolver::free_wake_active(int step) const {
  return step >= m_case.schedule.wake_start_revolution * m_per_rev - 0.5;
}

TrimControls AeroelasticSolver::controls() const {
  const PitchControl& p = m_case.operating.pitch;
  return {p.collective, p.cyclic_cos, p.cyclic_sin};
}

void AeroelasticSolver::add_structural_damping(int blade,
                                               std::vector<beam::DistributedLoad>& loads) const {
  if (!(m_lag_omega > 0.0) && !(m_torsion_omega > 0.0)) return;
  const beam::BladeStructure& bs = m_beams[blade];
  const auto& mesh = bs.system().mesh();
  // Twist rate: the beam's angular velocity about the span axis less the bearing's pitch rate.
  double pitch_rate = 0.0;
  panel_pitch(blade, m_aero->load_time(), &pitch_rate);
  const beam::V3<double> e = m_frames.span_axis();
  const double bearing = m_frames.beam_angle(pitch_rate);
  for (int i = 0; i < mesh.n_elements(); ++i) {
    const double r = bs.root_radius() + 0.5 * (mesh.node_arc[i] + mesh.node_arc[i + 1]);
    const beam::SectionProperties& p = mesh.elements[i].section;
    // Lag is motion along y_a, the direction of blade motion (chordwise b2 up to pitch and cone).
    if (m_lag_omega > 0.0)
      loads[i].force_dead[1] -= 2.0 * m_lag_damping * m_lag_omega * p.mass * bs.velocity(r)[1];
    if (m_torsion_omega > 0.0) {
      const beam::V3<double> w = bs.angular_velocity(r);
      const double twist_rate = w[0] * e[0] + w[1] * e[1] + w[2] * e[2] - bearing;
      const double m = 2.0 * m_torsion_damping * m_torsion_omega * p.I11 * twist_rate;
      for (int k = 0; k < 3; ++k) loads[i].moment_dead[k] -= m * e[k];
    }
  }
}

void AeroelasticSolver::beam_step(int blade, const std::vector<beam::DistributedLoad>& loads,
                                  double pitch) {
  m_beam_log.push_back(pitch);
  append_load_values(m_beam_log, loads);
  m_beams[blade].set_pitch(pitch);
  m_beams[blade].set_element_loads(loads);
  m_beams[blade].advance(m_dt);
}

particles::LinearFlow AeroelasticSolver::early_wake_inflow() const {
  const double R = m_case.rotor.radius;
  const double area = std::numbers::pi * R * R;
  const Vec3 v = m_aero->kinematics().free_stream();
  const Vec3 n{0.0, 0.0, 1.0};
  particles::LinearFlow f;
  if (m_case.schedule.early_wake_inflow == Schedule::EarlyWakeInflow::uniform) {
    f.u0_m_s = panel::glauert_inflow(m_last_thrust, m_case.operating.density, area, v, n);
    return f;
  }
  const panel::LinearInflow d = panel::drees_inflow(m_last_thrust, m_case.operating.density, area,
                                                    v, n, m_aero->kinematics().omega() * R);
  return panel::hub_frame_inflow(d, R, m_aero->kinematics().sense());
}

void AeroelasticSolver::advance() {
  const int n = m_steps;
  if (m_case.schedule.prescribed_early_wake) {
    std::optional<particles::LinearFlow> inflow;
    if (!free_wake_active(n)) inflow = early_wake_inflow();
    m_aero->set_prescribed_transport(inflow);
  }
  // The beams advance on the host while the wake convects (on the GPU: see start_advance), and
  // so does the next step's matrix.
  m_aero->start_advance();
  m_last_thrust = m_aero->rotor_loads().thrust;
  const auto beam_start = std::chrono::steady_clock::now();
  const double t = load_time();
  try {
    for (int b = 0; b < m_aero->blades(); ++b) {
      const SpanLoads strips =
          strip_loads(m_aero->section_loads(b), m_aero->node_radius(), m_aero->kinematics(),
                      m_aero->azimuth(b), m_beams[b], m_frames);
      std::vector<beam::DistributedLoad> now =
          element_loads(strips, m_beams[b], m_frames, ramp_factor(n));
      const bool extrapolate =
          m_case.discretisation.linear_load_extrapolation && !m_transferred[b].empty();
      m_applied[b] = extrapolate ? extrapolated(now, m_transferred[b]) : now;
      m_transferred[b] = std::move(now);
      add_structural_damping(b, m_applied[b]);
      beam_step(b, m_applied[b], m_frames.beam_angle(panel_pitch(b, t + m_dt)));
    }
    m_beam_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - beam_start).count();
    // The next step's mesh and matrix need only the beams: made while the wake still convects.
    update_deflections(t + m_dt);
    m_aero->prepare_next_step();
  } catch (...) {
    // The wake step may still run on its worker: let it end before anyone reads the wake.
    try {
      m_aero->finish_advance();
    } catch (...) {
    }
    throw;
  }
  m_aero->finish_advance();
  if (!free_wake_active(n) && m_aero->wake()->count() > 0) {
    particles::PruneCriteria pc;
    // Within one radius of the disc edge (see the header).
    const double r = 2.0 * m_case.rotor.radius;
    pc.use_box = true;
    pc.keep_box = particles::Box{Vec3{-r, -r, -r}, Vec3{r, r, r}};
    m_aero->wake()->prune(pc, m_aero->time());
  }
  ++m_steps;
}

void AeroelasticSolver::set_controls(const TrimControls& u) {
  PitchControl& p = m_case.operating.pitch;
  p.collective = u.collective;
  p.cyclic_cos = u.cyclic_cos;
  p.cyclic_sin = u.cyclic_sin;
  // A move (move_s > 0) starts at time(): the deflections of time() keep the old pitch, so the
  // mesh of the next step is the one the beams left, and the beams follow the move from their
  // next step on (beam_step). At once (move_s = 0), the next mesh takes the new pitch on the
  // deflections of the old one.
  const double move_s = m_case.operating.trim ? m_case.operating.trim->move_revolutions * 2.0 * pi /
                                                    m_case.operating.omega
                                              : 0.0;
  m_aero->set_pitch(p, move_s);
}

}  // namespace rw::coupling
