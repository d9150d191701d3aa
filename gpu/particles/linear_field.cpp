// Linear background flow on the CUDA backend (device pointers, on the engine's stream).
#include "common/particle_fields.hpp"
#include "gpu/particles/particle_ops.cuh"

namespace rw::particles {
namespace {

class CudaLinearField final : public ExternalField {
 public:
  explicit CudaLinearField(const LinearFlow& f) : m_flow(flatten<float>(f)) {}
  void add_velocity(const ParticleArraysView& p, const MutableVelocityView& out, bool want_gradient,
                    double, void* stream) override {
    gpu::add_linear_flow(p.x, p.y, p.z, p.count, m_flow, out.u, out.v, out.w,
                         want_gradient ? out.grad : nullptr, static_cast<cudaStream_t>(stream));
  }

 private:
  FlatLinearFlow<float> m_flow;
};

}  // namespace

std::unique_ptr<ExternalField> make_cuda_linear_field(const LinearFlow& flow) {
  return std::make_unique<CudaLinearField>(flow);
}

}  // namespace rw::particles
