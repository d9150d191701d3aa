#pragma once
// Trim of collective and cyclic pitch to a target thrust and hub roll and pitch moments.
//
// Each evaluation of the rotor is expensive (at least one revolution of the coupled solution), so
// the controller is a damped Newton iteration whose Jacobian starts from an estimate (finite
// differences or a blade-element model) and is refined by Broyden's rank-one update after every
// revolution: no extra evaluations are spent on the Jacobian once trim is under way. The update is
// damped after Powell so that noise in one revolution cannot make the Jacobian singular.
//
// Once met, a trim taken up again (the free wake moved the rotor off its target under the held
// controls) keeps the Jacobian it met the target with and takes a relaxed Newton step each time.
// The rotor then changes under the controls as the free wake develops, and a revolution's
// response lags the controls (the move fills part of it, and the wake shed under the old
// controls stays near the disc for a revolution or two): a secant would read both as slope.
// Model it as a revolution's mean answering g times as strongly as the Jacobian says (the free
// wake is not the wake the Jacobian was met in), a fraction a from the new controls and 1 - a
// from the last. A step of w J^-1 (target - f) then shrinks the error per update by the modulus
// of the roots of z^2 - (1 - w g a) z + w g (1 - a). At g = 1.6 and a = 0.6 they are a complex
// pair for either w, of modulus sqrt(w g (1 - a)): 0.80 for w = 1, swinging through the target
// and back, and 0.57 for w = 0.5, crossing it by about a tolerance (TrimController tests).
//
// Nor is g one number. Over the five relaxed updates of HART II at 4 deg steps the roll moment
// moved a third as far as the met Jacobian said, the thrust and the pitch moment about as far
// (perf/README.md, "Ten free revolutions"). A relaxed step then brings the one row in and leaves
// the other. With the controls held for more than one revolution between updates, the response
// read has seen more of the move, and a secant between two such responses is closer to a slope:
// retrim_secant turns Broyden's update back on there, from the second update of the trim taken
// up again (the first has no predecessor in the same wake). On HART II itself, two revolutions
// apart, two such secants did no better than the relaxed step. Perturbed runs since show why:
// the met Jacobian's hub-moment block is turned by 43 deg from the rotor's own, which the free
// wake changes by 16 % at most and the flap-mode estimate the trim starts from matches to 14 %;
// and a move takes three revolutions and more to settle, the first overshooting (perf/README.md,
// "Tried: updates two revolutions apart"). RetrimPolicy::jacobian therefore lets the trim taken
// up again step on a Jacobian of the caller's choice instead: on the flap-mode estimate, two
// updates three revolutions apart met the target in HART II's last revolution (residual 0.90,
// perf/README.md, "Trim met in the free wake").
#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace rw::coupling {

struct TrimControls {
  double collective = 0.0, cyclic_cos = 0.0, cyclic_sin = 0.0;  // rad
  Eigen::Vector3d vec() const { return {collective, cyclic_cos, cyclic_sin}; }
  static TrimControls from(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
};

struct RotorResponse {
  double thrust = 0.0, roll_moment = 0.0, pitch_moment = 0.0;  // N, N m, N m
  Eigen::Vector3d vec() const { return {thrust, roll_moment, pitch_moment}; }
};

struct TrimRecord {
  int iteration;
  TrimControls controls;
  RotorResponse response;
  double residual;  // scaled, see TrimController::scaled_residual
};

// Control updates in a trim history: the records off the target (residual 1 or more).
int updates_in(const std::vector<TrimRecord>& history);

// How a trim met once is taken up again (the header's comment says why each exists).
struct RetrimPolicy {
  double relaxation = 1.0;  // w above: the part of the Newton step taken
  bool secant = false;      // Broyden's update for responses fed two or more revolutions apart
  // Replaces the met Jacobian at the first meeting; unset, the met one is kept.
  std::optional<Eigen::Matrix3d> jacobian;
};

class TrimController {
 public:
  static constexpr double kDefaultMaxStep = 2.0 * 0.0174533;  // rad, 2 deg
  // jacobian: d(thrust, roll, pitch) / d(collective, cyclic_cos, cyclic_sin), SI per rad.
  // moment_scale: N m that counts as much as the thrust tolerance times the target thrust
  // (typically thrust target times rotor radius). In a coupled run the retrim policy comes from
  // the case's operating.trim.free_wake_retrim_relaxation, _hold (2 or more: secants) and
  // _jacobian.
  TrimController(RotorResponse target, TrimControls start, Eigen::Matrix3d jacobian,
                 double tolerance, double moment_scale, double max_step_rad = kDefaultMaxStep,
                 RetrimPolicy retrim = {});

  // Feeds the response to the current controls; returns the next controls to fly.
  TrimControls update(const RotorResponse& measured);

  bool converged() const { return m_converged; }
  // Met once: later updates take the policy's relaxation of the Newton step, on the met or the
  // policy's Jacobian, corrected by secants only with the policy's secant.
  bool met_once() const { return m_met_once; }
  const TrimControls& controls() const { return m_controls; }
  // Every response fed, a record each: control updates and the checks found within tolerance.
  const std::vector<TrimRecord>& history() const { return m_history; }
  int updates() const { return updates_in(m_history); }
  const Eigen::Matrix3d& jacobian() const { return m_jacobian; }
  // Fraction of the last Broyden correction applied (1: all of it; less: Powell's damping);
  // after met_once() without the policy's secant no correction is made and it keeps the last one's.
  double last_damping() const { return m_last_damping; }
  // max(|dT| / T*, |dMx| / scale, |dMy| / scale) / tolerance: below 1 means trimmed.
  double scaled_residual(const RotorResponse& r) const;

 private:
  Eigen::Vector3d m_target;
  TrimControls m_controls;
  Eigen::Matrix3d m_jacobian;
  double m_tolerance, m_moment_scale, m_max_step;
  RetrimPolicy m_retrim;
  bool m_converged = false;
  bool m_met_once = false;
  bool m_have_previous = false;
  double m_last_damping = 1.0;
  Eigen::Vector3d m_prev_x, m_prev_f;
  std::vector<TrimRecord> m_history;
};

}  // namespace rw::coupling
