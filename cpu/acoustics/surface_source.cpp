#include "cpu/acoustics/surface_source.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "cpu/acoustics/source_time_derivative.hpp"

namespace rw::acoustics {
namespace {

void check_history(const SurfaceSourceHistory& h) {
  const std::size_t n = h.frames.size();
  if (n < 4) throw Error("surface_emission: at least 4 source frames are needed");
  const double dtau = h.frames[1].tau_s - h.frames[0].tau_s;
  if (!(dtau > 0.0)) throw Error("surface_emission: source times must increase");
  for (std::size_t k = 0; k < n; ++k) {
    if (h.frames[k].panels.size() != h.geometry.size())
      throw Error("surface_emission: frame " + std::to_string(k) + " has " +
                  std::to_string(h.frames[k].panels.size()) + " panels, geometry has " +
                  std::to_string(h.geometry.size()));
    const double expected = h.frames[0].tau_s + k * dtau;
    if (std::abs(h.frames[k].tau_s - expected) > 1e-9 * dtau * (1.0 + k))
      throw Error("surface_emission: source frames must be uniformly spaced in time");
  }
  for (const SurfacePanelGeometry& g : h.geometry)
    if (!(g.chord_length_m > 0.0))
      throw Error("surface_emission: every panel needs chord_length_m > 0");
}

}  // namespace

EmissionSet surface_emission(const SurfaceSourceHistory& h, const Medium& medium,
                             const HubMotion& motion, bool include_thickness,
                             bool include_loading) {
  check_history(h);
  const int n = static_cast<int>(h.frames.size());
  const std::size_t n_pan = h.geometry.size();
  const double dtau = h.frames[1].tau_s - h.frames[0].tau_s;
  const bool per = h.periodic;
  const Vec3 V = motion.hub_velocity_m_s;
  const double rho0 = medium.density_kg_m3;

  EmissionSet es;
  es.tau0_s = h.frames[0].tau_s;
  es.dtau_s = dtau;
  es.n_steps = n;
  es.periodic = per;
  if (include_loading) es.loading.resize(n_pan * n);
  if (include_thickness) es.thickness.resize(2 * n_pan * n);

#pragma omp parallel
  {
    std::vector<Vec3> y(n), v(n), a(n), normal(n), chord(n), f(n), off(n);
    std::vector<double> q(n);
#pragma omp for schedule(static)
    for (long ip = 0; ip < static_cast<long>(n_pan); ++ip) {
      const std::size_t i = static_cast<std::size_t>(ip);
      for (int k = 0; k < n; ++k) {
        const SurfacePanelState& s = h.frames[k].panels[i];
        y[k] = s.centroid_m + h.frames[k].tau_s * V;
        v[k] = s.velocity_m_s + V;
        a[k] = s.acceleration_m_s2;
        normal[k] = s.normal;
        chord[k] = s.chord_dir;
      }
      if (!h.has_acceleration) a = source_time_derivative(v, dtau, per);
      if (include_loading) {
        for (int k = 0; k < n; ++k) {
          const SurfacePanelState& s = h.frames[k].panels[i];
          f[k] = (-s.pressure_jump_pa * s.area_m2) * s.normal;  // force on the fluid
        }
        const std::vector<Vec3> fdot = source_time_derivative(f, dtau, per);
        for (int k = 0; k < n; ++k)
          es.loading[i * n + k] = LoadingSample{y[k], v[k], a[k], f[k], fdot[k]};
      }
      if (include_thickness) {
        const SurfacePanelGeometry& g = h.geometry[i];
        const double h_mean = 0.5 * (g.half_thickness_front_m + g.half_thickness_back_m);
        const double dh = g.half_thickness_back_m - g.half_thickness_front_m;
        for (int side = 0; side < 2; ++side) {
          const double sgn = side == 0 ? 1.0 : -1.0;  // upper, lower
          for (int k = 0; k < n; ++k) off[k] = (sgn * h_mean) * normal[k];
          // Offsets rotate with the blade: their velocity and acceleration by differences.
          const std::vector<Vec3> off_v = source_time_derivative(off, dtau, per);
          const std::vector<Vec3> off_a = source_time_derivative(off_v, dtau, per);
          ThicknessSample* out = &es.thickness[(2 * i + side) * n];
          for (int k = 0; k < n; ++k) {
            const double a_k = h.frames[k].panels[i].area_m2;
            const Vec3 S = (sgn * a_k) * normal[k] - (dh * a_k / g.chord_length_m) * chord[k];
            out[k].y_m = y[k] + off[k];
            out[k].v_m_s = v[k] + off_v[k];
            out[k].a_m_s2 = a[k] + off_a[k];
            q[k] = rho0 * dot(out[k].v_m_s, S);  // rho0 v_n dS, v relative to the fluid
          }
          const std::vector<double> qdot = source_time_derivative(q, dtau, per);
          for (int k = 0; k < n; ++k) {
            out[k].q_kg_s = q[k];
            out[k].q_dot_kg_s2 = qdot[k];
          }
        }
      }
    }
  }
  return es;
}

}  // namespace rw::acoustics
