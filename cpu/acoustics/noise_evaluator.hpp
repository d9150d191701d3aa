#pragma once
// Source-time-dominant evaluation of Formulation 1A: each source sample emitted at tau reaches
// the observer at t = tau + s with the exact uniform-motion delay (retarded_time.hpp); each
// element's (t, p) series is interpolated onto one observer time grid and the elements summed.
// Thickness and loading are kept apart. Quadrupole (volume) sources are not included.
#include <string>
#include <vector>

#include "cpu/acoustics/emission_set.hpp"
#include "cpu/acoustics/medium.hpp"
#include "cpu/acoustics/observers.hpp"

namespace rw::acoustics {

enum class Interpolation { linear, cubic };

struct ObserverTimeGrid {
  enum class Mode {
    // One period of a periodic emission set, n_samples points, extended periodically.
    periodic,
    // Aperiodic: n_samples points over the window every element covers (per observer).
    window,
    // The given times for every observer (each must lie inside the covered window).
    explicit_times,
  };
  Mode mode = Mode::periodic;
  int n_samples = 1024;
  std::vector<double> times_s;
  Interpolation interpolation = Interpolation::cubic;
};

struct ObserverSignal {
  std::vector<double> t_s;
  std::vector<double> thickness_pa;
  std::vector<double> loading_pa;
  double total_pa(std::size_t i) const { return thickness_pa[i] + loading_pa[i]; }
};

struct NoiseResult {
  std::vector<ObserverSignal> signals;  // one per observer, same order as ObserverSet
  bool periodic = false;
  double period_s = 0.0;  // period of the signals when periodic
};

// Observer position in the medium frame at time t (m).
Vec3 observer_position(const Vec3& x0_m, const HubMotion& motion, double t_s);

// Evaluates all elements of `sources` at every observer; OpenMP over observers.
NoiseResult evaluate_noise(const EmissionSet& sources, const ObserverSet& observers,
                           const Medium& medium, const HubMotion& motion,
                           const ObserverTimeGrid& grid);

}  // namespace rw::acoustics
