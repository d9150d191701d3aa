#pragma once
// Source times at which a source description is sampled.
namespace rw::acoustics {

struct SourceTimeAxis {
  double tau0_s = 0.0;
  double dtau_s = 0.0;
  int n_steps = 0;
  bool periodic = false;  // n_steps * dtau_s is one period

  // One rotor revolution of period 2 pi / |omega|, n_steps samples, periodic.
  static SourceTimeAxis one_revolution(double omega_rad_s, int n_steps);
  // Aperiodic samples covering [tau_begin, tau_end] with steps of at most dtau_max.
  static SourceTimeAxis span(double tau_begin_s, double tau_end_s, double dtau_max_s);
};

}  // namespace rw::acoustics
