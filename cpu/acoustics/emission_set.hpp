#pragma once
// Source samples ready for the Formulation 1A kernels: every acoustic element's position,
// kinematics and strengths at uniformly spaced source times, already in the medium frame (fluid
// at rest). Built from surface histories (surface_source.hpp) or compact lines
// (compact_line_source.hpp); evaluated by evaluate_noise (noise_evaluator.hpp).
#include <cstddef>
#include <vector>

#include "common/vec3.hpp"

namespace rw::acoustics {

// Surface element of a closed (thickness) surface: q = rho0 v_n dS (kg/s), q_dot (kg/s^2).
struct ThicknessSample {
  Vec3 y_m, v_m_s, a_m_s2;
  double q_kg_s = 0.0, q_dot_kg_s2 = 0.0;
};

// Compact thickness element (point volume): jerk j needed by compact_thickness_pa.
struct CompactThicknessSample {
  Vec3 y_m, v_m_s, a_m_s2, j_m_s3;
  double volume_m3 = 0.0;
};

// Loading element: force on the fluid (N) and its source-time rate (N/s).
struct LoadingSample {
  Vec3 y_m, v_m_s, a_m_s2;
  Vec3 force_n, force_dot_n_s;
};

// Samples are stored element-major: sample k of element e is at [e * n_steps + k].
struct EmissionSet {
  double tau0_s = 0.0;  // first source time
  double dtau_s = 0.0;  // source time step
  int n_steps = 0;
  // True: the n_steps samples span exactly one period n_steps * dtau_s and repeat (steady
  // periodic state of a rotor, observers moving with the hub).
  bool periodic = false;
  std::vector<ThicknessSample> thickness;
  std::vector<CompactThicknessSample> compact_thickness;
  std::vector<LoadingSample> loading;

  double period_s() const { return n_steps * dtau_s; }
  std::size_t thickness_elements() const { return n_steps ? thickness.size() / n_steps : 0; }
  std::size_t compact_elements() const { return n_steps ? compact_thickness.size() / n_steps : 0; }
  std::size_t loading_elements() const { return n_steps ? loading.size() / n_steps : 0; }
};

}  // namespace rw::acoustics
