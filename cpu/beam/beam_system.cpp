#include "cpu/beam/beam_system.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "cpu/beam/dual_number.hpp"

namespace rw::beam {

BeamSystem::BeamSystem(BeamMesh mesh) : m_mesh(std::move(mesh)) {
  const int ne = m_mesh.n_elements(), nn = m_mesh.n_nodes();
  if (ne < 1 || nn != ne + 1)
    throw rw::InputError("beam: the mesh needs N >= 1 elements, N+1 nodes");
  m_fixed.assign(6 * nn, 0);
  m_prescribed.assign(6 * nn, 0.0);
  m_element_loads.assign(ne, {});
  m_point_loads.assign(nn, {});
  m_x = Eigen::VectorXd::Zero(n_unknowns());

  // Pattern: the union of the dense 24 x 24 element blocks on the diagonal.
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(ne * kLocal * kLocal);
  for (int i = 0; i < ne; ++i)
    for (int c = 0; c < kLocal; ++c)
      for (int r = 0; r < kLocal; ++r) trip.emplace_back(18 * i + r, 18 * i + c, 0.0);
  m_pattern.resize(n_unknowns(), n_unknowns());
  m_pattern.setFromTriplets(trip.begin(), trip.end());
  m_pattern.makeCompressed();
  m_slot.resize(ne * kLocal * kLocal);
  const int* outer = m_pattern.outerIndexPtr();
  const int* inner = m_pattern.innerIndexPtr();
  for (int i = 0; i < ne; ++i)
    for (int r = 0; r < kLocal; ++r)
      for (int c = 0; c < kLocal; ++c) {
        const int col = 18 * i + c, row = 18 * i + r;
        const int* p = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
        m_slot[(i * kLocal + r) * kLocal + c] = static_cast<int>(p - inner);
      }

  // Reference magnitudes for the Newton test: length, force and moment from the softest bending.
  const double len = m_mesh.node_arc.back();
  double ei = 1e300;
  for (const auto& e : m_mesh.elements) ei = std::min({ei, e.section.EI2, e.section.EI3});
  m_scale_u = len;
  m_scale_f = ei / (len * len);
  m_scale_m = ei / len;
  m_scale_v = 1.0;
  m_scale_w = 1.0;
}

void BeamSystem::fix(int node, int component, double value) {
  m_fixed[6 * node + component] = 1;
  m_prescribed[6 * node + component] = value;
  m_x[18 * node + component] = 0.0;  // the slot now holds the reaction
}

void BeamSystem::clamp(int node) {
  for (int k = 0; k < 6; ++k) fix(node, k, 0.0);
}

void BeamSystem::set_prescribed(int node, int component, double value) {
  m_prescribed[6 * node + component] = value;
}

void BeamSystem::clear_loads() {
  std::fill(m_element_loads.begin(), m_element_loads.end(), DistributedLoad{});
  std::fill(m_point_loads.begin(), m_point_loads.end(), PointLoad{});
}

std::array<double, 6> BeamSystem::node_values(const Eigen::VectorXd& x, int node) const {
  std::array<double, 6> v;
  for (int k = 0; k < 6; ++k)
    v[k] = m_fixed[6 * node + k] ? m_prescribed[6 * node + k] : x[18 * node + k];
  return v;
}

V3<double> BeamSystem::displacement(int node) const {
  const auto v = node_values(m_x, node);
  return {v[0], v[1], v[2]};
}
V3<double> BeamSystem::rotation_parameters(int node) const {
  const auto v = node_values(m_x, node);
  return {v[3], v[4], v[5]};
}
V3<double> BeamSystem::reaction_force(int node) const {
  V3<double> f{};
  for (int k = 0; k < 3; ++k) f[k] = m_fixed[6 * node + k] ? m_x[18 * node + k] : 0.0;
  return f;
}
V3<double> BeamSystem::reaction_moment(int node) const {
  V3<double> f{};
  for (int k = 0; k < 3; ++k) f[k] = m_fixed[6 * node + 3 + k] ? m_x[18 * node + 3 + k] : 0.0;
  return f;
}
V3<double> BeamSystem::element_force(int i) const {
  return {m_x[18 * i + 6], m_x[18 * i + 7], m_x[18 * i + 8]};
}
V3<double> BeamSystem::element_moment(int i) const {
  return {m_x[18 * i + 9], m_x[18 * i + 10], m_x[18 * i + 11]};
}
M3<double> BeamSystem::node_orientation(int node) const {
  return mul(wm::rotation_matrix(rotation_parameters(node)), m_mesh.node_frame[node]);
}

void BeamSystem::gather(int i, const Eigen::VectorXd& x, double* local) const {
  const auto a = node_values(x, i), b = node_values(x, i + 1);
  for (int k = 0; k < 6; ++k) {
    local[k] = a[k];
    local[18 + k] = b[k];
  }
  for (int k = 0; k < 12; ++k) local[6 + k] = x[18 * i + 6 + k];
}

ElementInputs BeamSystem::element_inputs(int i, const Eigen::VectorXd& x,
                                         const RateModel& rates) const {
  const BeamElement& e = m_mesh.elements[i];
  ElementInputs in;
  in.length = e.length;
  in.frame = e.frame;
  in.x0_mid = e.midpoint;
  in.compliance = &e.compliance;
  in.mass = &e.mass;
  in.mass_per_length = e.section.mass;
  in.cg = {0.0, e.section.cg_y, e.section.cg_z};
  in.omega = scale(m_omega, m_load_factor);
  in.gravity = scale(m_gravity, m_load_factor);
  const DistributedLoad& l = m_element_loads[i];
  in.load.force_dead = scale(l.force_dead, m_load_factor);
  in.load.moment_dead = scale(l.moment_dead, m_load_factor);
  in.load.force_follower = scale(l.force_follower, m_load_factor);
  in.load.moment_follower = scale(l.moment_follower, m_load_factor);
  in.load.offset = l.offset;
  in.a0 = rates.a0;
  if (!rates.node_history.empty()) {
    for (int k = 0; k < 6; ++k) {
      in.hist_a[k] = rates.node_history[6 * i + k];
      in.hist_b[k] = rates.node_history[6 * (i + 1) + k];
      in.hist_momenta[k] = rates.momentum_history[6 * i + k];
    }
  }
  // Chart of theta_b: the representation closer to theta_a (they differ only past phi = pi).
  const auto a = node_values(x, i), b = node_values(x, i + 1);
  const V3<double> ta{a[3], a[4], a[5]}, tb{b[3], b[4], b[5]};
  if (dot(tb, tb) > 1.0) {
    const V3<double> tb2 = wm::other_chart(tb);
    const V3<double> d1 = sub(tb, ta), d2 = sub(tb2, ta);
    in.b_other_chart = dot(d2, d2) < dot(d1, d1);
  }
  return in;
}

namespace {
// Point loads at a node: dead (a components) plus follower (turned by the node's rotation).
template <class S>
void point_load_terms(const PointLoad& p, const M3<double>& frame, const V3<S>& theta,
                      double factor, V3<S>& force, V3<S>& moment) {
  const M3<S> t = mul(wm::rotation_matrix(theta), frame);
  force = add(lift<S>(p.force_dead), mul<S>(t, p.force_follower));
  moment = add(lift<S>(p.moment_dead), mul<S>(t, p.moment_follower));
  force = scale(force, factor);
  moment = scale(moment, factor);
}
bool has_follower(const PointLoad& p) {
  return dot(p.force_follower, p.force_follower) + dot(p.moment_follower, p.moment_follower) > 0;
}
}  // namespace

void BeamSystem::residual(const Eigen::VectorXd& x, const RateModel& rates,
                          Eigen::VectorXd& r) const {
  r.setZero(n_unknowns());
  double local[kLocal], res[kLocal];
  for (int i = 0; i < m_mesh.n_elements(); ++i) {
    const ElementInputs in = element_inputs(i, x, rates);
    gather(i, x, local);
    element_residual<double>(in, local, res);
    for (int k = 0; k < kLocal; ++k) r[18 * i + k] += res[k];
  }
  for (int j = 0; j < m_mesh.n_nodes(); ++j) {
    const auto v = node_values(x, j);
    V3<double> f, m;
    point_load_terms<double>(m_point_loads[j], m_mesh.node_frame[j], {v[3], v[4], v[5]},
                             m_load_factor, f, m);
    for (int k = 0; k < 3; ++k) {
      r[18 * j + k] += f[k];
      r[18 * j + 3 + k] += m[k];
    }
    for (int k = 0; k < 6; ++k)
      if (m_fixed[6 * j + k]) r[18 * j + k] += x[18 * j + k];
  }
}

void BeamSystem::jacobian(const Eigen::VectorXd& x, const RateModel& rates, Eigen::VectorXd& r,
                          Eigen::SparseMatrix<double>& jac) const {
  if (jac.nonZeros() != m_pattern.nonZeros() || jac.rows() != m_pattern.rows()) jac = m_pattern;
  double* val = jac.valuePtr();
  std::fill(val, val + jac.nonZeros(), 0.0);
  r.setZero(n_unknowns());
  using D = Dual<kLocal>;
  double local[kLocal];
  D xd[kLocal], rd[kLocal];
  const int ne = m_mesh.n_elements();
  for (int i = 0; i < ne; ++i) {
    const ElementInputs in = element_inputs(i, x, rates);
    gather(i, x, local);
    for (int k = 0; k < kLocal; ++k) xd[k] = D::variable(local[k], k);
    element_residual<D>(in, xd, rd);
    bool free_col[kLocal];
    for (int k = 0; k < 6; ++k) {
      free_col[k] = !m_fixed[6 * i + k];
      free_col[18 + k] = !m_fixed[6 * (i + 1) + k];
    }
    for (int k = 6; k < 18; ++k) free_col[k] = true;
    const int* slot = &m_slot[i * kLocal * kLocal];
    for (int lr = 0; lr < kLocal; ++lr) {
      r[18 * i + lr] += rd[lr].v;
      for (int lc = 0; lc < kLocal; ++lc)
        if (free_col[lc]) val[slot[lr * kLocal + lc]] += rd[lr].d[lc];
    }
  }
  for (int j = 0; j < m_mesh.n_nodes(); ++j) {
    // Slots of node j's 6 x 6 diagonal block, taken from an adjacent element.
    const int e = j < ne ? j : ne - 1, off = j < ne ? 0 : 18;
    auto slot = [&](int a, int b) { return m_slot[(e * kLocal + off + a) * kLocal + off + b]; };
    const auto v = node_values(x, j);
    const PointLoad& p = m_point_loads[j];
    using D3 = Dual<3>;
    const V3<D3> th{D3::variable(v[3], 0), D3::variable(v[4], 1), D3::variable(v[5], 2)};
    V3<D3> f, m;
    point_load_terms<D3>(p, m_mesh.node_frame[j], th, m_load_factor, f, m);
    for (int k = 0; k < 3; ++k) {
      r[18 * j + k] += f[k].v;
      r[18 * j + 3 + k] += m[k].v;
    }
    if (has_follower(p)) {
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) {
          if (m_fixed[6 * j + 3 + c]) continue;
          val[slot(k, 3 + c)] += f[k].d[c];
          val[slot(3 + k, 3 + c)] += m[k].d[c];
        }
    }
    for (int k = 0; k < 6; ++k)
      if (m_fixed[6 * j + k]) {
        r[18 * j + k] += x[18 * j + k];
        val[slot(k, k)] += 1.0;
      }
  }
}

RateModel BeamSystem::steady_rates() const { return RateModel{}; }

void BeamSystem::momenta(const Eigen::VectorXd& x, std::vector<double>& out) const {
  out.assign(6 * m_mesh.n_elements(), 0.0);
  double local[kLocal];
  const RateModel none;
  for (int i = 0; i < m_mesh.n_elements(); ++i) {
    const ElementInputs in = element_inputs(i, x, none);
    gather(i, x, local);
    V3<double> p, h;
    element_momenta<double>(in, local, p, h);
    for (int k = 0; k < 3; ++k) {
      out[6 * i + k] = p[k];
      out[6 * i + 3 + k] = h[k];
    }
  }
}

RateModel BeamSystem::linearisation_rates(const Eigen::VectorXd& x) const {
  RateModel rm;
  rm.a0 = 1.0;
  rm.node_history.resize(6 * m_mesh.n_nodes());
  for (int j = 0; j < m_mesh.n_nodes(); ++j) {
    const auto v = node_values(x, j);
    for (int k = 0; k < 6; ++k) rm.node_history[6 * j + k] = -v[k];
  }
  momenta(x, rm.momentum_history);
  for (double& h : rm.momentum_history) h = -h;
  return rm;
}

void BeamSystem::rescale_rotations(Eigen::VectorXd& x) {
  for (int j = 0; j < m_mesh.n_nodes(); ++j) {
    if (m_fixed[6 * j + 3] || m_fixed[6 * j + 4] || m_fixed[6 * j + 5]) continue;
    const V3<double> c{x[18 * j + 3], x[18 * j + 4], x[18 * j + 5]};
    if (dot(c, c) <= 16.0) continue;
    const V3<double> cs = wm::other_chart(c);
    for (int k = 0; k < 3; ++k) x[18 * j + 3 + k] = cs[k];
  }
}

double BeamSystem::update_measure(const Eigen::VectorXd& dx, const Eigen::VectorXd& x) const {
  // Eight classes of unknowns, each with its own magnitude: u, theta, reaction force, reaction
  // moment, F, M, V, Omega. Converged when every update is below rtol of its class size.
  const int ne = m_mesh.n_elements();
  auto cls = [&](int idx) {
    const int blk = idx / 18, k = idx % 18;
    if (k < 6) {
      const bool fixed = m_fixed[6 * blk + k];
      return k < 3 ? (fixed ? 2 : 0) : (fixed ? 3 : 1);
    }
    return 4 + (k - 6) / 3;
  };
  const double floor_[8] = {m_scale_u, 1.0,       m_scale_f, m_scale_m,
                            m_scale_f, m_scale_m, m_scale_v, m_scale_w};
  double mag[8];
  std::copy(floor_, floor_ + 8, mag);
  const int n = 18 * ne + 6;
  for (int i = 0; i < n; ++i) mag[cls(i)] = std::max(mag[cls(i)], std::abs(x[i]));
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(dx[i])) return 1e300;
    worst = std::max(worst, std::abs(dx[i]) / (m_rtol * mag[cls(i)]));
  }
  return worst;
}

NewtonReport BeamSystem::newton(const RateModel& rates) {
  NewtonReport rep;
  Eigen::VectorXd r(n_unknowns()), dx;
  const bool dynamic = rates.a0 != 0.0;
  const bool allow_rescale = !dynamic;  // histories are fixed during a time step
  bool refresh = !(dynamic && m_reuse && m_lu && m_lu_a0 == rates.a0);
  rep.last_update = 1e300;
  for (int it = 1; it <= m_max_iterations; ++it) {
    const bool fresh = refresh;
    if (fresh) {
      jacobian(m_x, rates, r, m_jac);
      if (!m_lu) {
        m_lu = std::make_unique<Eigen::SparseLU<Eigen::SparseMatrix<double>>>();
        m_lu->analyzePattern(m_jac);
      }
      m_lu->factorize(m_jac);
      m_lu_a0 = rates.a0;
      if (m_lu->info() != Eigen::Success) {
        m_lu_a0 = -1.0;
        throw rw::DivergenceError("beam: singular Jacobian (check the boundary conditions)");
      }
      ++rep.jacobians;
    } else {
      residual(m_x, rates, r);
    }
    dx = m_lu->solve(-r);
    m_x += dx;
    if (allow_rescale) rescale_rotations(m_x);
    rep.iterations = it;
    const double previous = rep.last_update;
    rep.last_update = update_measure(dx, m_x);
    if (!std::isfinite(rep.last_update) || rep.last_update > 1e200) break;
    // Converged: below tolerance, or (full Newton) stalled at round-off within 1e3 of it, so a
    // tolerance tighter than the conditioning allows does not turn a converged solve into a
    // failure.
    const bool stalled =
        fresh && it > 2 && rep.last_update <= 1e3 && rep.last_update > 0.5 * previous;
    if (rep.last_update <= 1.0 || stalled) {
      rep.total_iterations = it;
      return rep;
    }
    // A reused Jacobian must contract the update at least tenfold per iteration.
    refresh = fresh || rep.last_update > 0.1 * previous;
  }
  m_lu_a0 = -1.0;
  std::ostringstream os;
  os << "beam: Newton did not converge in " << m_max_iterations << " iterations (scaled update "
     << rep.last_update << ")";
  throw rw::DivergenceError(os.str());
}

NewtonReport BeamSystem::solve_steady(int load_steps) {
  if (load_steps < 1) throw rw::InputError("beam: load_steps: expected at least 1");
  NewtonReport total;
  for (int s = 1; s <= load_steps; ++s) {
    m_load_factor = static_cast<double>(s) / load_steps;
    NewtonReport rep;
    try {
      rep = newton(steady_rates());
    } catch (...) {
      m_load_factor = 1.0;  // leave the loads as the caller set them
      throw;
    }
    total.iterations = rep.iterations;
    total.jacobians += rep.jacobians;
    total.total_iterations += rep.iterations;
    total.last_update = rep.last_update;
  }
  m_load_factor = 1.0;
  return total;
}

}  // namespace rw::beam
