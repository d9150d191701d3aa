// Linear background flow on the CPU backend (host pointers).
#include "common/particle_fields.hpp"

namespace rw::particles {
namespace {

class CpuLinearField final : public ExternalField {
 public:
  explicit CpuLinearField(const LinearFlow& f) : m_flow(flatten<double>(f)) {}
  void add_velocity(const ParticleArraysView& p, const MutableVelocityView& out, bool want_gradient,
                    double, void*) override {
    float* o[3] = {out.u, out.v, out.w};
    for (std::size_t i = 0; i < p.count; ++i) {
      const double x[3] = {p.x[i], p.y[i], p.z[i]};
      double u[3], g[9];
      linear_flow_at(m_flow, x, u, g);
      for (int r = 0; r < 3; ++r) o[r][i] += float(u[r]);
      if (want_gradient)
        for (int k = 0; k < 9; ++k) out.grad[k][i] += float(g[k]);
    }
  }

 private:
  FlatLinearFlow<double> m_flow;
};

}  // namespace

std::unique_ptr<ExternalField> make_cpu_linear_field(const LinearFlow& flow) {
  return std::make_unique<CpuLinearField>(flow);
}

std::unique_ptr<ExternalField> make_linear_field(Backend backend, const LinearFlow& flow) {
  return backend == Backend::cuda ? make_cuda_linear_field(flow) : make_cpu_linear_field(flow);
}

}  // namespace rw::particles
