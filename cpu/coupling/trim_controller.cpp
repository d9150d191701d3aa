#include "trim_controller.hpp"

#include <algorithm>
#include <cmath>

namespace rw::coupling {

TrimController::TrimController(RotorResponse target, TrimControls start, Eigen::Matrix3d jacobian,
                               double tolerance, double moment_scale, double max_step_rad,
                               RetrimPolicy retrim)
    : m_target(target.vec()),
      m_controls(start),
      m_jacobian(std::move(jacobian)),
      m_tolerance(tolerance),
      m_moment_scale(moment_scale),
      m_max_step(max_step_rad),
      m_retrim(std::move(retrim)) {}

double TrimController::scaled_residual(const RotorResponse& r) const {
  const Eigen::Vector3d d = r.vec() - m_target;
  const double t = std::abs(d[0]) / std::max(std::abs(m_target[0]), 1e-30);
  const double m = std::max(std::abs(d[1]), std::abs(d[2])) / m_moment_scale;
  return std::max(t, m) / m_tolerance;
}

int updates_in(const std::vector<TrimRecord>& history) {
  return static_cast<int>(std::count_if(history.begin(), history.end(),
                                        [](const TrimRecord& r) { return r.residual >= 1.0; }));
}

TrimControls TrimController::update(const RotorResponse& measured) {
  const Eigen::Vector3d x = m_controls.vec(), f = measured.vec();
  const double res = scaled_residual(measured);
  m_history.push_back({int(m_history.size()), m_controls, measured, res});
  if (res < 1.0) {
    // Held from here on. A later update (the trim taken up again under the free wake) keeps this
    // Jacobian (or the policy's), and with the policy's secant makes secants from its second on:
    // never across the change of wake, hence no predecessor after the first meeting. See the
    // header.
    if (!m_met_once) {
      m_have_previous = false;
      if (m_retrim.jacobian) m_jacobian = *m_retrim.jacobian;
    }
    m_converged = true;
    m_met_once = true;
    return m_controls;
  }
  m_converged = false;
  if (m_have_previous && (!m_met_once || m_retrim.secant)) {
    // Broyden's "good" update: the secant condition J dx = df along the last step only, damped
    // after Powell (1970) so that the determinant keeps its sign and shrinks by at most
    // kPowellSigma. A revolution's response carries the wake's scatter; a secant across a short
    // step then reads that scatter as slope, and an undamped update can turn the Jacobian
    // singular or reverse the sign of d(thrust)/d(collective), after which the Newton steps run
    // away from trim. det(J + theta u dx^T / |dx|^2) = det(J) (1 + theta gamma), with
    // u = df - J dx and gamma = dx^T J^-1 u / |dx|^2.
    // A response the step moved by less than the trim tolerance (what a revolution's scatter is
    // judged against) keeps its row: its secant would be mostly that scatter. Near trim the
    // steps are small, and the moments' rows would otherwise take the wake's noise as slope.
    constexpr double kPowellSigma = 0.1;
    const Eigen::Vector3d dx = x - m_prev_x, df = f - m_prev_f;
    const double dx2 = dx.squaredNorm();
    if (dx2 > 1e-16) {
      const Eigen::Vector3d predicted = m_jacobian * dx;
      const Eigen::Vector3d scatter =
          m_tolerance * Eigen::Vector3d(std::abs(m_target[0]), m_moment_scale, m_moment_scale);
      Eigen::Vector3d u = df - predicted;
      for (int i = 0; i < 3; ++i)
        if (std::max(std::abs(df[i]), std::abs(predicted[i])) <= scatter[i]) u[i] = 0.0;
      const double gamma = dx.dot(m_jacobian.fullPivLu().solve(u)) / dx2;
      const double theta = 1.0 + gamma >= kPowellSigma ? 1.0 : (1.0 - kPowellSigma) / -gamma;
      m_jacobian += theta * (u * dx.transpose()) / dx2;
      m_last_damping = theta;
    }
  }
  m_prev_x = x;
  m_prev_f = f;
  m_have_previous = true;
  Eigen::Vector3d step = m_jacobian.fullPivLu().solve(m_target - f);
  if (m_met_once) step *= m_retrim.relaxation;
  // Limit the change of pitch per update: the wake needs time to follow, and a wrong early
  // Jacobian must not throw the rotor into stall.
  const double largest = step.cwiseAbs().maxCoeff();
  if (largest > m_max_step) step *= m_max_step / largest;
  m_controls = TrimControls::from(x + step);
  return m_controls;
}

}  // namespace rw::coupling
