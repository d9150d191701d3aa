// Linear background flow on the CUDA backend (device pointers, on the engine's stream).
#include "common/particle_fields.hpp"
#include "gpu/particles/particle_ops.cuh"

namespace rw::particles {
namespace {

class CudaLinearField final : public ExternalField {
 public:
  explicit CudaLinearField(const LinearFlow& f) {
    for (int r = 0; r < 3; ++r) {
      m_u0[r] = float(f.u0_m_s[r]);
      m_lo[r] = float(f.clamp_lo[r]);
      m_hi[r] = float(f.clamp_hi[r]);
      for (int c = 0; c < 3; ++c) m_L[3 * r + c] = float(f.gradient_1_s[r][c]);
    }
  }
  void add_velocity(const ParticleArraysView& p, const MutableVelocityView& out, bool want_gradient,
                    double, void* stream) override {
    gpu::add_linear_flow(p.x, p.y, p.z, p.count, m_u0, m_L, m_lo, m_hi, out.u, out.v, out.w,
                         want_gradient ? out.grad : nullptr, static_cast<cudaStream_t>(stream));
  }

 private:
  float m_u0[3];
  float m_L[9];
  float m_lo[3], m_hi[3];
};

}  // namespace

std::unique_ptr<ExternalField> make_cuda_linear_field(const LinearFlow& flow) {
  return std::make_unique<CudaLinearField>(flow);
}

}  // namespace rw::particles
