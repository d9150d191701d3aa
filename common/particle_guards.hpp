#pragma once
// Blow-up guards of the particle engine, shared by every backend: a step whose result has NaN or
// Inf, a strength above the absolute bound, strength growth beyond the per-step factor, or a
// particle beyond the distance bound stops the run with a DivergenceError that says which and
// where.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "common/error.hpp"
#include "common/particle_types.hpp"
#include "common/vec3.hpp"

namespace rw::particles {

inline void check_guards(const ParticleDiagnostics& d, const ParticleOptions& o,
                         double max_alpha_before, double time_s, double dt_s) {
  char when[96];
  std::snprintf(when, sizeof when, "vortex-particle step from t = %.6g s (dt = %.3g s)", time_s,
                dt_s);
  const std::string w(when);
  if (d.non_finite > 0)
    throw DivergenceError(w + ": " + std::to_string(d.non_finite) + " of " +
                          std::to_string(d.count) +
                          " particles have a NaN or Inf position, strength or core size; reduce "
                          "the time step or enlarge the cores");
  char buf[256];
  if (d.max_alpha > o.max_alpha_m3_s) {
    std::snprintf(buf, sizeof buf, ": max |alpha| = %.3g m^3/s exceeds the bound %.3g m^3/s",
                  d.max_alpha, o.max_alpha_m3_s);
    throw DivergenceError(w + buf);
  }
  if (max_alpha_before > 0.0 && d.max_alpha > o.max_alpha_growth_per_step * max_alpha_before) {
    std::snprintf(buf, sizeof buf,
                  ": max |alpha| grew from %.3g to %.3g m^3/s in one step (bound: factor %.3g); "
                  "the stretching term is unstable at this time step",
                  max_alpha_before, d.max_alpha, o.max_alpha_growth_per_step);
    throw DivergenceError(w + buf);
  }
  if (d.max_distance > o.max_distance_m) {
    std::snprintf(buf, sizeof buf, ": a particle is %.3g m from the origin (bound %.3g m)",
                  d.max_distance, o.max_distance_m);
    throw DivergenceError(w + buf);
  }
}

// A batch handed to append(): InputError for non-finite values or a core size <= 0, naming the
// entry. Tag and birth time may be absent (null): they default to 0.
inline void check_batch(const ParticleArraysView& b) {
  for (std::size_t i = 0; i < b.count; ++i) {
    const float v[8] = {
        b.x[i],       b.y[i],       b.z[i],     b.alpha_x[i],
        b.alpha_y[i], b.alpha_z[i], b.sigma[i], b.birth_time ? b.birth_time[i] : 0.0f};
    for (float f : v) {
      if (!std::isfinite(f))
        throw InputError("particle batch, entry " + std::to_string(i) +
                         ": position, strength, core size and birth time must be finite");
    }
    if (!(b.sigma[i] > 0.0f))
      throw InputError("particle batch, entry " + std::to_string(i) +
                       ": sigma = " + std::to_string(b.sigma[i]) + " m: expected a core size > 0");
  }
}

// The arguments of move(): equal lengths, indices below count, finite positions; or InputError.
inline void check_move(std::size_t count, std::size_t indices, const std::uint32_t* index,
                       std::size_t positions, const Vec3f* position) {
  if (indices != positions)
    throw InputError("particle move: " + std::to_string(indices) + " indices but " +
                     std::to_string(positions) + " positions");
  for (std::size_t k = 0; k < indices; ++k) {
    if (index[k] >= count)
      throw InputError("particle move, entry " + std::to_string(k) + ": index " +
                       std::to_string(index[k]) + " but " + std::to_string(count) + " particles");
    if (!std::isfinite(position[k].x + position[k].y + position[k].z))
      throw InputError("particle move, entry " + std::to_string(k) +
                       ": the position must be finite");
  }
}

// The factor handed to set_relaxation(), or InputError.
inline double checked_relaxation(double factor) {
  if (!(factor >= 0.0 && factor <= 1.0))
    throw InputError("vortex-particle relaxation: the factor " + std::to_string(factor) +
                     " must lie in [0, 1]");
  return factor;
}

}  // namespace rw::particles
