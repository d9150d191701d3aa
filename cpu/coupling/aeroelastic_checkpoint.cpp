// The coupled solver's checkpoint (AeroelasticSolver::save / restore): controls, the beams'
// replay log, the deflections, the panel solver's step-to-step state and the particles.
#include <cmath>

#include "common/error.hpp"
#include "cpu/coupling/aeroelastic_solver.hpp"

namespace rw::coupling {
namespace {

constexpr int kLoadValues = 12;  // force and moment, dead, components in a, per element
// Version of the checkpoint's content (2: panel solver state saved directly, no re-seat data;
// 3: the prescribed early wake's inflow thrust; 4: the last transferred loads; 5: a move of the
// controls under way; 6: the stretching guard's reference).
constexpr int kCheckpointFormat = 6;

void put_particles(Checkpoint& cp, const std::string& key, const particles::ParticleArrays& a) {
  cp.put(key + ".x", std::span<const float>(a.x));
  cp.put(key + ".y", std::span<const float>(a.y));
  cp.put(key + ".z", std::span<const float>(a.z));
  cp.put(key + ".ax", std::span<const float>(a.alpha_x));
  cp.put(key + ".ay", std::span<const float>(a.alpha_y));
  cp.put(key + ".az", std::span<const float>(a.alpha_z));
  cp.put(key + ".sigma", std::span<const float>(a.sigma));
  cp.put(key + ".birth", std::span<const float>(a.birth_time));
  cp.put(key + ".tag", std::span<const std::int32_t>(a.tag));
}

particles::ParticleArrays get_particles(const Checkpoint& cp, const std::string& key) {
  particles::ParticleArrays a;
  a.x = cp.f32(key + ".x");
  a.y = cp.f32(key + ".y");
  a.z = cp.f32(key + ".z");
  a.alpha_x = cp.f32(key + ".ax");
  a.alpha_y = cp.f32(key + ".ay");
  a.alpha_z = cp.f32(key + ".az");
  a.sigma = cp.f32(key + ".sigma");
  a.birth_time = cp.f32(key + ".birth");
  a.tag = cp.i32(key + ".tag");
  return a;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

std::vector<Vec3> points(const std::vector<double>& v) {
  if (v.size() % 3 != 0) throw InputError("checkpoint: point array of unexpected size");
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < v.size(); k += 3) out.push_back(Vec3{v[k], v[k + 1], v[k + 2]});
  return out;
}

void put_aero_state(Checkpoint& cp, const panel::RotorSolverState& s) {
  const std::vector<double> clock{s.time, s.load_time, static_cast<double>(s.steps),
                                  s.has_markers ? 1.0 : 0.0, s.strongest_release};
  cp.put("aero.clock", std::span<const double>(clock));
  cp.put("aero.gamma", std::span<const double>(s.gamma));
  cp.put("aero.gamma_prev", std::span<const double>(s.gamma_prev));
  const std::vector<double> e = flatten(s.strip_end), m = flatten(s.markers);
  cp.put("aero.strip_end", std::span<const double>(e));
  cp.put("aero.markers", std::span<const double>(m));
  const PitchControl& a = s.control_move.from;
  const std::vector<double> move{a.collective, a.cyclic_cos, a.cyclic_sin, s.control_move.start,
                                 s.control_move.duration};
  cp.put("aero.control_move", std::span<const double>(move));
}

// `pitch`: the case's controls; a move's starting ones share their higher harmonics.
panel::RotorSolverState get_aero_state(const Checkpoint& cp, const PitchControl& pitch) {
  panel::RotorSolverState s;
  const std::vector<double>& clock = cp.f64("aero.clock");
  if (clock.size() != 5) throw InputError("checkpoint: aero.clock of unexpected size");
  s.time = clock[0];
  s.load_time = clock[1];
  s.steps = static_cast<int>(std::lround(clock[2]));
  s.has_markers = clock[3] != 0.0;
  s.strongest_release = clock[4];
  s.gamma = cp.f64("aero.gamma");
  s.gamma_prev = cp.f64("aero.gamma_prev");
  s.strip_end = points(cp.f64("aero.strip_end"));
  s.markers = points(cp.f64("aero.markers"));
  const std::vector<double>& move = cp.f64("aero.control_move");
  if (move.size() != 5) throw InputError("checkpoint: aero.control_move of unexpected size");
  s.control_move.from = pitch;
  s.control_move.from.collective = move[0];
  s.control_move.from.cyclic_cos = move[1];
  s.control_move.from.cyclic_sin = move[2];
  s.control_move.start = move[3];
  s.control_move.duration = move[4];
  return s;
}

std::vector<double> flatten(const std::vector<std::vector<panel::StationDeflection>>& d) {
  std::vector<double> v;
  for (const auto& blade : d)
    for (const panel::StationDeflection& s : blade)
      for (const Vec3* p : {&s.displacement, &s.rotation, &s.velocity, &s.angular_velocity})
        v.insert(v.end(), {p->x, p->y, p->z});
  return v;
}

void unflatten(const std::vector<double>& v,
               std::vector<std::vector<panel::StationDeflection>>& d) {
  std::size_t k = 0;
  for (auto& blade : d)
    for (panel::StationDeflection& s : blade)
      for (Vec3* p : {&s.displacement, &s.rotation, &s.velocity, &s.angular_velocity}) {
        if (k + 3 > v.size()) throw InputError("checkpoint: deflection arrays too short");
        *p = Vec3{v[k], v[k + 1], v[k + 2]};
        k += 3;
      }
}

}  // namespace

std::vector<std::int32_t> AeroelasticSolver::layout() const {
  const Discretisation& d = m_case.discretisation;
  return {m_aero->blades(), d.chordwise_panels, d.spanwise_panels, m_per_rev, d.beam_elements};
}

void AeroelasticSolver::append_load_values(std::vector<double>& out,
                                           const std::vector<beam::DistributedLoad>& loads) {
  for (const beam::DistributedLoad& l : loads)
    for (auto v : beam::kLoadVectors) out.insert(out.end(), (l.*v).begin(), (l.*v).end());
}

std::vector<beam::DistributedLoad> AeroelasticSolver::load_values(const std::vector<double>& values,
                                                                  std::size_t& k, int elements) {
  if (values.size() < k + static_cast<std::size_t>(kLoadValues) * elements)
    throw InputError("checkpoint: load record shorter than the beam's elements need");
  std::vector<beam::DistributedLoad> loads(elements);
  for (beam::DistributedLoad& l : loads)
    for (auto v : beam::kLoadVectors)
      for (double& x : l.*v) x = values[k++];
  return loads;
}

void AeroelasticSolver::save(Checkpoint& cp) {
  // A restored solver has no panel matrix to reuse; neither has this one from here on.
  m_aero->drop_factorisation();
  cp.put("format", static_cast<double>(kCheckpointFormat));
  cp.put("steps", static_cast<double>(m_steps));
  const std::vector<std::int32_t> layout = this->layout();
  cp.put("layout", std::span<const std::int32_t>(layout));
  const TrimControls u = controls();
  const std::vector<double> uv{u.collective, u.cyclic_cos, u.cyclic_sin};
  cp.put("controls", std::span<const double>(uv));
  cp.put("last_thrust", m_last_thrust);
  cp.put("beam_log", std::span<const double>(m_beam_log));
  std::vector<double> transferred;
  for (const auto& loads : m_transferred) append_load_values(transferred, loads);
  cp.put("transferred_loads", std::span<const double>(transferred));
  const std::vector<double> d = flatten(m_defl);
  cp.put("deflections", std::span<const double>(d));
  put_aero_state(cp, m_aero->state());
  particles::ParticleArrays w;
  m_aero->wake()->download(w);
  put_particles(cp, "wake", w);
}

void AeroelasticSolver::restore(const Checkpoint& cp) {
  if (m_steps != 0) throw Error("coupled solver: restore needs a freshly built solver");
  if (!cp.has("format") || cp.scalar("format") != kCheckpointFormat)
    throw InputError("checkpoint: written by an older version of the coupled solver (format " +
                     std::string(cp.has("format") ? "differs" : "unmarked") +
                     "); rerun from the start");
  if (cp.i32("layout") != layout())
    throw InputError(
        "checkpoint: written for another discretisation (blades, panels, azimuth "
        "step or beam elements differ from the case)");
  const std::vector<double>& uv = cp.f64("controls");
  PitchControl& p = m_case.operating.pitch;
  p.collective = uv.at(0);
  p.cyclic_cos = uv.at(1);
  p.cyclic_sin = uv.at(2);
  m_aero->set_pitch(p);
  m_last_thrust = cp.scalar("last_thrust");
  // Replay the beams from their steady start under the logged pitch and loads.
  const std::vector<double>& log = cp.f64("beam_log");
  const int nb = m_aero->blades();
  const int ne = m_beams.front().system().mesh().n_elements();
  const std::size_t per_blade = 1 + static_cast<std::size_t>(kLoadValues) * ne;
  const int steps = static_cast<int>(std::lround(cp.scalar("steps")));
  if (log.size() != per_blade * nb * steps) throw InputError("checkpoint: beam log size mismatch");
  std::size_t k = 0;
  for (int n = 0; n < steps; ++n)
    for (int b = 0; b < nb; ++b) {
      const double pitch = log[k++];
      std::vector<beam::DistributedLoad> loads = load_values(log, k, ne);
      beam_step(b, loads, pitch);
      m_applied[b] = std::move(loads);
    }
  m_steps = steps;
  const std::vector<double>& transferred = cp.f64("transferred_loads");
  if (transferred.size() != (steps > 0 ? per_blade - 1 : 0) * nb)
    throw InputError("checkpoint: transferred loads size mismatch");
  k = 0;
  for (int b = 0; b < nb && steps > 0; ++b) m_transferred[b] = load_values(transferred, k, ne);
  unflatten(cp.f64("deflections"), m_defl);
  for (int b = 0; b < nb; ++b) m_aero->set_deflections(b, m_defl[b]);
  m_aero->set_state(get_aero_state(cp, m_case.operating.pitch));
  m_aero->wake()->clear();
  const particles::ParticleArrays w = get_particles(cp, "wake");
  if (w.size() > 0) m_aero->wake()->append(w.view());
}

}  // namespace rw::coupling
