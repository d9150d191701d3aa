// OpenMP backend of the panel kernels: the reference implementation, in double precision.
#include <omp.h>

#include "common/panel_ring.hpp"
#include "cpu/panel/panel_kernels.hpp"

namespace rw::panel {
namespace {

class CpuPanelKernels final : public PanelKernels {
 public:
  Backend backend() const override { return Backend::cpu; }

  void influence_matrix(std::span<const Vec3> points, std::span<const Vec3> normals,
                        std::span<const double> rc, double core, std::vector<double>& a) override {
    const long n = static_cast<long>(points.size());
    const long m = static_cast<long>(rc.size() / 12);
    a.assign(static_cast<std::size_t>(n * m), 0.0);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const Vec3 p = points[i], nrm = normals[i];
      for (long r = 0; r < m; ++r) {
        const double* c = rc.data() + 12 * r;
        const Vec3 u = ring_velocity(p, Vec3{c[0], c[1], c[2]}, Vec3{c[3], c[4], c[5]},
                                     Vec3{c[6], c[7], c[8]}, Vec3{c[9], c[10], c[11]}, core);
        a[static_cast<std::size_t>(i * m + r)] = dot(u, nrm);
      }
    }
  }

  void segment_velocity(const SegmentSet& segments, std::span<const Vec3> points,
                        std::span<Vec3> u) override {
    const SegmentArrays s = segments.view();
    const long n = static_cast<long>(points.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) u[i] = segments_velocity_at(s, points[i], 0.0);
  }

  void set_field_segments(const SegmentSet& segments) override { m_field = segments; }

  void add_field_at_particles(const particles::ParticleArraysView& p,
                              const particles::MutableVelocityView& out, bool want_gradient,
                              void* /*stream*/) override {
    const SegmentArrays s = m_field.view();
    const long n = static_cast<long>(p.count);
    const bool grad = want_gradient && out.grad[0] != nullptr;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const Vec3 x{p.x[i], p.y[i], p.z[i]};
      const double core = p.sigma ? p.sigma[i] : 0.0;
      Vec3 u;
      if (grad) {
        double g[9];
        u = segments_velocity_gradient_at(s, x, core, g);
        for (int k = 0; k < 9; ++k)
          if (out.grad[k]) out.grad[k][i] += static_cast<float>(g[k]);
      } else {
        u = segments_velocity_at(s, x, core);
      }
      out.u[i] += static_cast<float>(u.x);
      out.v[i] += static_cast<float>(u.y);
      out.w[i] += static_cast<float>(u.z);
    }
  }

 private:
  SegmentSet m_field;
};

}  // namespace

std::unique_ptr<PanelKernels> make_cpu_panel_kernels() {
  return std::make_unique<CpuPanelKernels>();
}

std::unique_ptr<PanelKernels> make_panel_kernels(Backend backend) {
  return backend == Backend::cuda ? make_cuda_panel_kernels() : make_cpu_panel_kernels();
}

}  // namespace rw::panel
