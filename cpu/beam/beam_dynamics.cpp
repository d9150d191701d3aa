// Time integration of the beam: second-order backward differences (BDF2, variable step) with a
// backward-Euler start-up step, Newton on the analytic Jacobian at every step.
#include <cmath>

#include "cpu/beam/beam_system.hpp"

namespace rw::beam {

void BeamSystem::start_dynamics() {
  // At rest in frame a: every rate zero, so the velocity unknowns follow from the velocity
  // relations, V = (R C)^T w x (x0 + u) and Omega = (R C)^T w (element rows 12..17).
  const int ne = m_mesh.n_elements();
  double local[kLocal];
  for (int i = 0; i < ne; ++i) {
    gather(i, m_x, local);
    V3<double> ta{local[3], local[4], local[5]}, tb{local[21], local[22], local[23]};
    if (element_inputs(i, m_x, RateModel{}).b_other_chart) tb = wm::other_chart(tb);
    const M3<double> t =
        mul(wm::rotation_matrix(scale(add(ta, tb), 0.5)), m_mesh.elements[i].frame);
    V3<double> pos = m_mesh.elements[i].midpoint;
    for (int k = 0; k < 3; ++k) pos[k] += 0.5 * (local[k] + local[18 + k]);
    const V3<double> v = mul_t<double>(t, cross(m_omega, pos)), w = mul_t<double>(t, m_omega);
    for (int k = 0; k < 3; ++k) {
      m_x[18 * i + 12 + k] = v[k];
      m_x[18 * i + 15 + k] = w[k];
    }
  }
  const int nn = m_mesh.n_nodes();
  m_q_n.resize(6 * nn);
  for (int j = 0; j < nn; ++j) {
    const auto v = node_values(m_x, j);
    for (int k = 0; k < 6; ++k) m_q_n[6 * j + k] = v[k];
  }
  m_q_nm1 = m_q_n;
  momenta(m_x, m_p_n);
  m_p_nm1 = m_p_n;
  m_q_rate.assign(6 * nn, 0.0);
  m_x_n = m_x;
  m_x_nm1 = m_x;
  m_steps_taken = 0;
  m_dt_prev = 0.0;
}

V3<double> BeamSystem::velocity(int node) const {
  if (m_q_rate.empty()) return {};
  return {m_q_rate[6 * node], m_q_rate[6 * node + 1], m_q_rate[6 * node + 2]};
}
V3<double> BeamSystem::rotation_rate(int node) const {
  if (m_q_rate.empty()) return {};
  return {m_q_rate[6 * node + 3], m_q_rate[6 * node + 4], m_q_rate[6 * node + 5]};
}

NewtonReport BeamSystem::step(double dt) {
  if (m_steps_taken < 0) start_dynamics();
  // rate(q_(n+1)) = a0 q_(n+1) + b1 q_n + b2 q_(n-1).
  double a0, b1, b2;
  double w = 0.0;  // step ratio dt_n / dt_(n-1)
  if (m_steps_taken == 0) {
    a0 = 1.0 / dt;  // backward Euler, first order
    b1 = -1.0 / dt;
    b2 = 0.0;
  } else {
    w = dt / m_dt_prev;  // BDF2 on a variable grid
    a0 = (1.0 + 2.0 * w) / ((1.0 + w) * dt);
    b1 = -(1.0 + w) / dt;
    b2 = w * w / ((1.0 + w) * dt);
  }
  RateModel rates;
  rates.a0 = a0;
  rates.node_history.resize(m_q_n.size());
  for (std::size_t k = 0; k < m_q_n.size(); ++k)
    rates.node_history[k] = b1 * m_q_n[k] + b2 * m_q_nm1[k];
  rates.momentum_history.resize(m_p_n.size());
  for (std::size_t k = 0; k < m_p_n.size(); ++k)
    rates.momentum_history[k] = b1 * m_p_n[k] + b2 * m_p_nm1[k];

  // Predictor: linear extrapolation of the last two states (the previous state on the first step).
  if (m_steps_taken > 0) m_x = m_x_n + w * (m_x_n - m_x_nm1);
  const NewtonReport rep = newton(rates);

  const int nn = m_mesh.n_nodes();
  std::vector<double> q(6 * nn);
  for (int j = 0; j < nn; ++j) {
    const auto v = node_values(m_x, j);
    for (int k = 0; k < 6; ++k) q[6 * j + k] = v[k];
  }
  for (std::size_t k = 0; k < q.size(); ++k) m_q_rate[k] = a0 * q[k] + rates.node_history[k];
  std::vector<double> p;
  momenta(m_x, p);

  // Rescale rotations past pi after the step, with their histories and rates on the new chart.
  for (int j = 0; j < nn; ++j) {
    if (m_fixed[6 * j + 3] || m_fixed[6 * j + 4] || m_fixed[6 * j + 5]) continue;
    V3<double> c{q[6 * j + 3], q[6 * j + 4], q[6 * j + 5]};
    const double cc = dot(c, c);
    if (cc <= 16.0) continue;
    V3<double> rate{m_q_rate[6 * j + 3], m_q_rate[6 * j + 4], m_q_rate[6 * j + 5]};
    const double g = 2.0 * dot(c, rate) / cc;
    rate = scale(sub(rate, scale(c, g)), -16.0 / cc);
    auto flip = [](double* v) {
      const V3<double> cv{v[0], v[1], v[2]};
      if (dot(cv, cv) == 0.0) return;
      const V3<double> o = wm::other_chart(cv);
      for (int k = 0; k < 3; ++k) v[k] = o[k];
    };
    flip(&q[6 * j + 3]);
    flip(&m_q_n[6 * j + 3]);
    flip(&m_x[18 * j + 3]);
    flip(&m_x_n[18 * j + 3]);
    for (int k = 0; k < 3; ++k) m_q_rate[6 * j + 3 + k] = rate[k];
  }
  m_q_nm1.swap(m_q_n);
  m_q_n.swap(q);
  m_p_nm1.swap(m_p_n);
  m_p_n.swap(p);
  m_x_nm1 = m_x_n;
  m_x_n = m_x;
  m_dt_prev = dt;
  m_time += dt;
  ++m_steps_taken;
  return rep;
}

}  // namespace rw::beam
