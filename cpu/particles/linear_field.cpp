// Linear background flow on the CPU backend (host pointers).
#include "common/particle_fields.hpp"

namespace rw::particles {
namespace {

class CpuLinearField final : public ExternalField {
 public:
  explicit CpuLinearField(const LinearFlow& f) : m_flow(f) {}
  void add_velocity(const ParticleArraysView& p, const MutableVelocityView& out, bool want_gradient,
                    double, void*) override {
    const auto& L = m_flow.gradient_1_s;
    for (std::size_t i = 0; i < p.count; ++i) {
      const double x[3] = {p.x[i], p.y[i], p.z[i]};
      float* o[3] = {out.u, out.v, out.w};
      for (int r = 0; r < 3; ++r)
        o[r][i] += float(m_flow.u0_m_s[r] + L[r][0] * x[0] + L[r][1] * x[1] + L[r][2] * x[2]);
      if (want_gradient)
        for (int k = 0; k < 9; ++k) out.grad[k][i] += float(L[k / 3][k % 3]);
    }
  }

 private:
  LinearFlow m_flow;
};

}  // namespace

std::unique_ptr<ExternalField> make_cpu_linear_field(const LinearFlow& flow) {
  return std::make_unique<CpuLinearField>(flow);
}

std::unique_ptr<ExternalField> make_linear_field(Backend backend, const LinearFlow& flow) {
  return backend == Backend::cuda ? make_cuda_linear_field(flow) : make_cpu_linear_field(flow);
}

}  // namespace rw::particles
