#pragma once
// The panel method's compute kernels, declared once and implemented per backend (OpenMP on the
// CPU, CUDA on the GPU), chosen by make_panel_kernels(Backend). The per-pair arithmetic lives in
// common/panel_ring.hpp and common/panel_segment_field.hpp and is shared by both.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "common/backend.hpp"
#include "common/panel_segment_field.hpp"
#include "common/particle_types.hpp"
#include "common/vec3.hpp"

namespace rw::panel {

// Vortex segments with circulation (m^2/s) and core radius (m), host structure of arrays. Header
// only, so the CUDA backend's host code uses it without linking the CPU library.
class SegmentSet {
 public:
  void clear() {
    for (auto* v : arrays()) v->clear();
  }
  void add(const Vec3& a, const Vec3& b, double gamma, double core) {
    const double vals[8] = {a.x, a.y, a.z, b.x, b.y, b.z, gamma, core};
    int k = 0;
    for (auto* v : arrays()) v->push_back(vals[k++]);
  }
  // The four segments c0->c1->c2->c3->c0 of a ring.
  void add_ring(const Vec3& c0, const Vec3& c1, const Vec3& c2, const Vec3& c3, double gamma,
                double core) {
    add(c0, c1, gamma, core);
    add(c1, c2, gamma, core);
    add(c2, c3, gamma, core);
    add(c3, c0, gamma, core);
  }
  int size() const { return static_cast<int>(m_gamma.size()); }
  SegmentArrays view() const {
    return SegmentArrays{m_ax.data(), m_ay.data(),    m_az.data(),   m_bx.data(), m_by.data(),
                         m_bz.data(), m_gamma.data(), m_core.data(), size()};
  }
  // The 8 arrays of size() values back to back (ax, ay, az, bx, by, bz, gamma, core), for uploads.
  std::vector<double> packed() const {
    std::vector<double> out;
    out.reserve(8 * m_gamma.size());
    for (const auto* v : {&m_ax, &m_ay, &m_az, &m_bx, &m_by, &m_bz, &m_gamma, &m_core})
      out.insert(out.end(), v->begin(), v->end());
    return out;
  }

 private:
  std::array<std::vector<double>*, 8> arrays() {
    return {&m_ax, &m_ay, &m_az, &m_bx, &m_by, &m_bz, &m_gamma, &m_core};
  }
  std::vector<double> m_ax, m_ay, m_az, m_bx, m_by, m_bz, m_gamma, m_core;
};

// The same field with fewer segments: segments joining the same two points with the same core
// are one segment carrying their net circulation (reversed ones count negative), and those whose
// circulations cancel exactly are dropped. Neighbouring rings of a lattice share every inner
// edge, so a blade's rings, its strip and the pending lines shrink to about half their segments;
// the field is the same up to round-off, since it is linear in the circulations. Order: first
// occurrence of each edge.
SegmentSet merge_shared_edges(const SegmentSet& in);

class PanelKernels {
 public:
  virtual ~PanelKernels() = default;
  virtual Backend backend() const = 0;

  // Normal-velocity influence coefficients of unit vortex rings (K&P eq. 12.25):
  // a[i * rings + r] = n_i . ring_velocity(x_i, ring r, core). ring_corners holds 12 values per
  // ring (c0..c3, xyz each).
  virtual void influence_matrix(std::span<const Vec3> points, std::span<const Vec3> normals,
                                std::span<const double> ring_corners, double core,
                                std::vector<double>& a) = 0;

  // Velocity (m/s) induced by the segments at host points; overwrites u.
  virtual void segment_velocity(const SegmentSet& segments, std::span<const Vec3> points,
                                std::span<Vec3> u) = 0;

  // The segments that make up the external field of the particle engine (uploaded to the device
  // on the CUDA backend), then their velocity and gradient added at the particles, all in the
  // particle engine's memory space (see particles::ExternalField).
  virtual void set_field_segments(const SegmentSet& segments) = 0;
  virtual void add_field_at_particles(const particles::ParticleArraysView& p,
                                      const particles::MutableVelocityView& out, bool want_gradient,
                                      void* stream) = 0;
  // theta in (0, 1): add_field_at_particles takes far segments as clusters expanded to dipole
  // order (cpu/panel/segment_clusters.hpp), the particle tree's companion; 0, the default, sums
  // every segment. The CUDA backend always sums every segment.
  virtual void set_far_field_theta(double /*theta*/) {}
};

std::unique_ptr<PanelKernels> make_panel_kernels(Backend backend);
std::unique_ptr<PanelKernels> make_cpu_panel_kernels();
// From gpu/panel, or from a CPU file that throws rw::Error when CUDA is not built.
std::unique_ptr<PanelKernels> make_cuda_panel_kernels();

}  // namespace rw::panel
