// OpenMP backend of the panel kernels: the reference implementation, in double precision.
//
// The segment fields (blade lattice at the particles, most of a CPU rotor step) are summed per
// target as an `omp simd` reduction over the segments' SoA arrays, on the branch-free pair forms
// of common/vortex_segment.hpp (the CUDA kernels' arithmetic). Only the order of the sums differs
// from the per-target loops of common/panel_segment_field.hpp. The file is built with
// -ffp-contract=fast, -fno-math-errno and -fno-trapping-math (see cpu/panel/CMakeLists.txt; no
// reassociation beyond the simd reduction, not -ffast-math), and each sum is compiled for AVX-512,
// AVX2+FMA and baseline SSE2, picked at load time, so the build needs no -march flag.
#include <omp.h>

#include <optional>

#include "common/panel_ring.hpp"
#include "cpu/panel/panel_kernels.hpp"
#include "cpu/panel/segment_clusters.hpp"
#include "cpu/panel/segment_sums.hpp"

namespace rw::panel {
namespace {

// GCC function multiversioning; the attribute sits on the functions holding the simd loops, since
// a loop inlined into a clone from a function without it is not vectorised for the clone's ISA.
#define RW_SEGMENT_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))

// Velocity at (px, py, pz) of all segments, pair cores max(segment core, target_core): out[3].
RW_SEGMENT_CLONES void target_velocity(const SegmentArrays& s, double px, double py, double pz,
                                       double target_core, double* out) {
  const double* __restrict ax = s.ax;
  const double* __restrict ay = s.ay;
  const double* __restrict az = s.az;
  const double* __restrict bx = s.bx;
  const double* __restrict by = s.by;
  const double* __restrict bz = s.bz;
  const double* __restrict gm = s.gamma;
  const double* __restrict cr = s.core;
  const Vec3 p{px, py, pz};
  double U0 = 0, U1 = 0, U2 = 0;
#pragma omp simd reduction(+ : U0, U1, U2)
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{ax[k], ay[k], az[k]}, b{bx[k], by[k], bz[k]};
    const Vec3 u = segment_velocity_core(p, a, b, pair_core(cr[k], target_core)) * gm[k];
    U0 += u.x;
    U1 += u.y;
    U2 += u.z;
  }
  out[0] = U0;
  out[1] = U1;
  out[2] = U2;
}

// Same with the gradient: out[3] velocity, then out[3 + 3 i + j] = du_i/dx_j. Its head repeats
// target_velocity's on purpose: the simd loop vectorises on local restrict pointers and scalar
// accumulators, which a shared helper returning the pair terms would hide from the compiler.
RW_SEGMENT_CLONES void target_velocity_gradient(const SegmentArrays& s, double px, double py,
                                                double pz, double target_core, double* out) {
  const double* __restrict ax = s.ax;
  const double* __restrict ay = s.ay;
  const double* __restrict az = s.az;
  const double* __restrict bx = s.bx;
  const double* __restrict by = s.by;
  const double* __restrict bz = s.bz;
  const double* __restrict gm = s.gamma;
  const double* __restrict cr = s.core;
  const Vec3 p{px, py, pz};
  double U0 = 0, U1 = 0, U2 = 0;
  double G0 = 0, G1 = 0, G2 = 0, G3 = 0, G4 = 0, G5 = 0, G6 = 0, G7 = 0, G8 = 0;
#pragma omp simd reduction(+ : U0, U1, U2, G0, G1, G2, G3, G4, G5, G6, G7, G8)
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{ax[k], ay[k], az[k]}, b{bx[k], by[k], bz[k]};
    const SegmentFieldT<double> f =
        segment_velocity_gradient_pair(p, a, b, pair_core(cr[k], target_core), gm[k]);
    U0 += f.u.x;
    U1 += f.u.y;
    U2 += f.u.z;
    G0 += f.gx.x;
    G1 += f.gx.y;
    G2 += f.gx.z;
    G3 += f.gy.x;
    G4 += f.gy.y;
    G5 += f.gy.z;
    G6 += f.gz.x;
    G7 += f.gz.y;
    G8 += f.gz.z;
  }
  const double r[12] = {U0, U1, U2, G0, G1, G2, G3, G4, G5, G6, G7, G8};
  for (int k = 0; k < 12; ++k) out[k] = r[k];
}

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
    for (long i = 0; i < n; ++i) {
      double v[3];
      target_velocity(s, points[i].x, points[i].y, points[i].z, 0.0, v);
      u[i] = Vec3{v[0], v[1], v[2]};
    }
  }

  void set_field_segments(const SegmentSet& segments) override {
    m_field = segments;
    m_clusters.reset();
  }
  void set_far_field_theta(double theta) override { m_far_theta = theta; }

  void add_field_at_particles(const particles::ParticleArraysView& p,
                              const particles::MutableVelocityView& out, bool want_gradient,
                              void* /*stream*/) override {
    const bool grad = want_gradient && out.grad[0] != nullptr;
    // Few particles or few segments: the clusters would save nothing.
    if (m_far_theta > 0.0 && p.count >= 2048 && m_field.size() >= 256) {
      if (!m_clusters) m_clusters.emplace(m_field);
      m_clusters->add_field(p, out, grad, m_far_theta);
      return;
    }
    const SegmentArrays s = m_field.view();
    const long n = static_cast<long>(p.count);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const double core = p.sigma ? p.sigma[i] : 0.0;
      double r[12];
      if (grad) {
        target_velocity_gradient(s, p.x[i], p.y[i], p.z[i], core, r);
        for (int k = 0; k < 9; ++k)
          if (out.grad[k]) out.grad[k][i] += static_cast<float>(r[3 + k]);
      } else {
        target_velocity(s, p.x[i], p.y[i], p.z[i], core, r);
      }
      out.u[i] += static_cast<float>(r[0]);
      out.v[i] += static_cast<float>(r[1]);
      out.w[i] += static_cast<float>(r[2]);
    }
  }

 private:
  SegmentSet m_field;
  double m_far_theta = 0.0;
  std::optional<SegmentClusters> m_clusters;  // of m_field, built at its first use
};

}  // namespace

void cpu::segment_sums(const SegmentArrays& s, const Vec3& x, double target_core, bool gradient,
                       double* out) {
  if (gradient) {
    target_velocity_gradient(s, x.x, x.y, x.z, target_core, out);
  } else {
    target_velocity(s, x.x, x.y, x.z, target_core, out);
  }
}

std::unique_ptr<PanelKernels> make_cpu_panel_kernels() {
  return std::make_unique<CpuPanelKernels>();
}

std::unique_ptr<PanelKernels> make_panel_kernels(Backend backend) {
  return backend == Backend::cuda ? make_cuda_panel_kernels() : make_cpu_panel_kernels();
}

}  // namespace rw::panel
