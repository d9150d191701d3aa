#pragma once
// The assembled nonlinear beam: unknowns, boundary conditions, loads, residual, analytic sparse
// Jacobian and the Newton solver shared by the static, steady, dynamic and modal analyses.
//
// Unknown vector (banded: element i couples entries 18 i ... 18 i + 23):
//   node j    at 18 j     : six entries; a free component k holds the displacement u_k (k < 3) or
//                           the rotation parameter theta_{k-3}; a fixed component holds the
//                           support reaction (force for k < 3, moment otherwise, a components).
//   element i at 18 i + 6 : F (3), M (3) in B, V (3), Omega (3) in B.
// So a clamped root carries its reactions and a free tip its displacement and rotation, as in
// Hodges (1990) and Shang (1995). Rotation parameters are rescaled past |theta| = 4 (phi = pi).
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <array>
#include <memory>
#include <vector>

#include "cpu/beam/beam_loads.hpp"
#include "cpu/beam/beam_mesh.hpp"
#include "cpu/beam/element_residual.hpp"

namespace rw::beam {

struct NewtonReport {
  int iterations = 0;        // Newton iterations of the last solve
  int jacobians = 0;         // Jacobian evaluations and factorisations among them
  int total_iterations = 0;  // summed over load steps
  double last_update = 0.0;  // scaled size of the last update (converged when <= 1)
};

// Time-derivative model for one evaluation: rate(q) = a0 q + history_q for nodal (u, theta) and
// element momenta (p, h). Steady and static states use a0 = 0 and zero history.
struct RateModel {
  double a0 = 0.0;
  std::vector<double> node_history;      // 6 per node
  std::vector<double> momentum_history;  // 6 per element
};

class BeamSystem {
 public:
  explicit BeamSystem(BeamMesh mesh);

  const BeamMesh& mesh() const { return m_mesh; }
  int n_unknowns() const { return 18 * m_mesh.n_elements() + 6; }

  // Boundary conditions: component 0..2 displacement, 3..5 rotation parameter, fixed at `value`.
  void fix(int node, int component, double value = 0.0);
  void clamp(int node);
  void set_prescribed(int node, int component, double value);
  bool is_fixed(int node, int component) const { return m_fixed[6 * node + component]; }

  // Angular velocity of frame a relative to an inertial frame [rad/s] and gravity [m/s^2].
  void set_frame_rotation(const V3<double>& omega) { m_omega = omega; }
  const V3<double>& frame_rotation() const { return m_omega; }
  void set_gravity(const V3<double>& g) { m_gravity = g; }

  DistributedLoad& element_load(int i) { return m_element_loads[i]; }
  PointLoad& point_load(int node) { return m_point_loads[node]; }
  void clear_loads();

  // State.
  const Eigen::VectorXd& state() const { return m_x; }
  void set_state(const Eigen::VectorXd& x) { m_x = x; }
  V3<double> displacement(int node) const;         // [m], a components
  V3<double> rotation_parameters(int node) const;  // Wiener-Milenkovic, rotation in a
  V3<double> reaction_force(int node) const;       // support force on the beam [N] (fixed comps)
  V3<double> reaction_moment(int node) const;      // [N m]
  V3<double> element_force(int i) const;           // F in B [N]
  V3<double> element_moment(int i) const;          // M in B [N m]
  // Deformed section frame at a node, B -> a.
  M3<double> node_orientation(int node) const;

  // Static or steady (rotating frame, time derivatives zero) equilibrium. Loads, gravity and the
  // frame's angular velocity are raised linearly over `load_steps` Newton solves.
  NewtonReport solve_steady(int load_steps = 1);

  // Dynamics. start_dynamics() takes the current displacements, rotations and internal loads as
  // the initial condition, at rest in frame a (every rate zero; the velocity unknowns are reset to
  // match), e.g. a steady solution; the first step after it is backward Euler (first order),
  // later ones variable-step BDF2.
  void start_dynamics();
  NewtonReport step(double dt);
  double time() const { return m_time; }
  // Rates of the nodal (u, theta) after the last step (zero right after start_dynamics).
  V3<double> velocity(int node) const;
  V3<double> rotation_rate(int node) const;  // d theta / dt

  // Residual and Jacobian of the system at x under the rate model (public for the tests and the
  // modal analysis). The Jacobian's sparsity pattern is fixed.
  void residual(const Eigen::VectorXd& x, const RateModel& rates, Eigen::VectorXd& r) const;
  void jacobian(const Eigen::VectorXd& x, const RateModel& rates, Eigen::VectorXd& r,
                Eigen::SparseMatrix<double>& j) const;
  RateModel steady_rates() const;
  // Rate model for the linearisation about x: a0 = 1, histories that make every rate zero at x.
  RateModel linearisation_rates(const Eigen::VectorXd& x) const;

  // Rescales rotation parameters past |theta| = 4 and keeps the rate histories on the same chart.
  void rescale_rotations(Eigen::VectorXd& x);

  // Newton tolerance on the scaled update (default 1e-10 relative).
  void set_tolerance(double relative) { m_rtol = relative; }
  void set_max_iterations(int n) { m_max_iterations = n; }
  // Time steps may start from the factorised Jacobian of the previous step (same rate
  // coefficient) and refresh it as soon as an iteration contracts the update by less than 10x;
  // steady solves always use a fresh Jacobian per iteration. Default on.
  void set_jacobian_reuse(bool on) { m_reuse = on; }

 private:
  ElementInputs element_inputs(int i, const Eigen::VectorXd& x, const RateModel& rates) const;
  void gather(int i, const Eigen::VectorXd& x, double* local) const;
  NewtonReport newton(const RateModel& rates);
  double update_measure(const Eigen::VectorXd& dx, const Eigen::VectorXd& x) const;
  std::array<double, 6> node_values(const Eigen::VectorXd& x, int node) const;
  void momenta(const Eigen::VectorXd& x, std::vector<double>& out) const;

  BeamMesh m_mesh;
  std::vector<char> m_fixed;         // 6 per node
  std::vector<double> m_prescribed;  // 6 per node
  std::vector<DistributedLoad> m_element_loads;
  std::vector<PointLoad> m_point_loads;
  V3<double> m_omega{}, m_gravity{};
  double m_load_factor = 1.0;
  Eigen::VectorXd m_x;

  // Sparsity pattern and slots of each element's 24 x 24 block in the value array.
  Eigen::SparseMatrix<double> m_pattern;
  std::vector<int> m_slot;
  // Factorisation with the ordering analysed once (held by pointer: SparseLU is not movable).
  std::unique_ptr<Eigen::SparseLU<Eigen::SparseMatrix<double>>> m_lu;
  double m_lu_a0 = -1.0;  // rate coefficient of the factorised Jacobian (-1: none)
  bool m_reuse = true;
  Eigen::SparseMatrix<double> m_jac;

  // Dynamics: nodal values and element momenta at t_n and t_(n-1), last step size.
  std::vector<double> m_q_n, m_q_nm1, m_p_n, m_p_nm1, m_q_rate;
  Eigen::VectorXd m_x_n, m_x_nm1;
  int m_steps_taken = -1;  // -1: dynamics not started
  double m_dt_prev = 0.0, m_time = 0.0;

  double m_rtol = 1e-10;
  int m_max_iterations = 30;
  double m_scale_u = 1.0, m_scale_f = 1.0, m_scale_m = 1.0, m_scale_v = 1.0, m_scale_w = 1.0;
};

}  // namespace rw::beam
