#include "cpu/acoustics/rigid_blade_surface.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"

namespace rw::acoustics {

double naca4_half_thickness(double x, double t) {
  x = std::clamp(x, 0.0, 1.0);
  return 5.0 * t *
         (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
          0.1036 * x * x * x * x);
}

std::vector<double> cosine_chord_edges(int n) {
  std::vector<double> e(n + 1);
  for (int i = 0; i <= n; ++i) e[i] = 0.5 * (1.0 - std::cos(pi * i / n));
  e[0] = 0.0;
  e[n] = 1.0;
  return e;
}

SectionProperties faceted_section(const RigidBladeRotor& r) {
  const std::vector<double> e = cosine_chord_edges(r.chordwise_panels);
  double area = 0.0, moment = 0.0;
  for (int i = 0; i < r.chordwise_panels; ++i) {
    const double h0 = naca4_half_thickness(e[i], r.thickness_ratio);
    const double h1 = naca4_half_thickness(e[i + 1], r.thickness_ratio);
    const double dx = e[i + 1] - e[i];
    const double a = dx * (h0 + h1);  // upper + lower trapezoid, in chord^2
    // Centroid of a trapezoid with parallel sides h0 at x0 and h1 at x1.
    const double xc = e[i] + dx * (h0 + 2.0 * h1) / (3.0 * (h0 + h1));
    area += a;
    moment += a * xc;
  }
  return SectionProperties{area * r.chord_m * r.chord_m, moment / area};
}

std::vector<double> strip_radii(const RigidBladeRotor& r) {
  std::vector<double> s;
  const double w = (r.radius_m - r.root_cutout_m) / r.spanwise_panels;
  for (int j = 0; j < r.spanwise_panels; ++j) s.push_back(r.root_cutout_m + (j + 0.5) * w);
  return s;
}

SurfaceSourceHistory rigid_blade_history(
    const RigidBladeRotor& r, int n_steps,
    const std::function<double(int, int, double)>& pressure_jump) {
  if (r.blade_count < 1 || r.chordwise_panels < 1 || r.spanwise_panels < 1 || n_steps < 4 ||
      !(r.radius_m > r.root_cutout_m) || !(r.chord_m > 0.0) || r.omega_rad_s == 0.0)
    throw Error("rigid_blade_history: inconsistent rotor description");
  const std::vector<double> e = cosine_chord_edges(r.chordwise_panels);
  const std::vector<double> radii = strip_radii(r);
  const double width = (r.radius_m - r.root_cutout_m) / r.spanwise_panels;
  const double sgn = r.omega_rad_s > 0.0 ? 1.0 : -1.0;

  SurfaceSourceHistory h;
  h.periodic = true;
  h.has_acceleration = true;
  for (int b = 0; b < r.blade_count; ++b)
    for (int j = 0; j < r.spanwise_panels; ++j)
      for (int i = 0; i < r.chordwise_panels; ++i)
        h.geometry.push_back(
            SurfacePanelGeometry{(e[i + 1] - e[i]) * r.chord_m,
                                 naca4_half_thickness(e[i], r.thickness_ratio) * r.chord_m,
                                 naca4_half_thickness(e[i + 1], r.thickness_ratio) * r.chord_m});

  const double dtau = 2.0 * pi / std::abs(r.omega_rad_s) / n_steps;
  const double cp = std::cos(r.pitch_rad), sp = std::sin(r.pitch_rad);
  h.frames.resize(n_steps);
  for (int k = 0; k < n_steps; ++k) {
    SurfaceSourceFrame& f = h.frames[k];
    f.tau_s = k * dtau;
    f.panels.reserve(h.geometry.size());
    for (int b = 0; b < r.blade_count; ++b) {
      const double psi = r.psi0_rad + 2.0 * pi * b / r.blade_count + r.omega_rad_s * f.tau_s;
      const Vec3 er{std::cos(psi), std::sin(psi), 0.0};
      const Vec3 em = sgn * Vec3{-std::sin(psi), std::cos(psi), 0.0};  // direction of motion
      const Vec3 ez{0.0, 0.0, 1.0};
      // Leading edge ahead in the direction of motion, raised by the pitch angle.
      const Vec3 chord_dir = -cp * em - sp * ez;
      const Vec3 normal = -sp * em + cp * ez;
      for (int j = 0; j < r.spanwise_panels; ++j)
        for (int i = 0; i < r.chordwise_panels; ++i) {
          const double xc = 0.5 * (e[i] + e[i + 1]);
          const Vec3 rho = radii[j] * er + ((xc - r.pitch_axis_chord) * r.chord_m) * chord_dir;
          SurfacePanelState s;
          s.centroid_m = rho;
          s.normal = normal;
          s.chord_dir = chord_dir;
          s.area_m2 = (e[i + 1] - e[i]) * r.chord_m * width;
          // Rigid rotation about +z: v = omega x rho, a = omega x (omega x rho).
          const Vec3 w{0.0, 0.0, r.omega_rad_s};
          s.velocity_m_s = cross(w, rho);
          s.acceleration_m_s2 = cross(w, s.velocity_m_s);
          const int idx = j * r.chordwise_panels + i;
          s.pressure_jump_pa = pressure_jump ? pressure_jump(b, idx, psi) : 0.0;
          f.panels.push_back(s);
        }
    }
  }
  return h;
}

}  // namespace rw::acoustics
