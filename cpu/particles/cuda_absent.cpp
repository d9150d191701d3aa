// Linked only into builds without the CUDA backend: the CUDA particle engine is then an Error.
#include "common/error.hpp"
#include "common/particle_engine.hpp"

namespace rw::particles {
std::unique_ptr<ParticleEngine> make_cuda_particle_engine(const ParticleOptions&) {
  throw Error(
      "vortex-particle engine: this build has no CUDA backend (nvcc was not found when it "
      "was configured); use the cpu backend");
}
}  // namespace rw::particles

#include "common/particle_fields.hpp"

namespace rw::particles {
std::unique_ptr<ExternalField> make_cuda_linear_field(const LinearFlow&) {
  throw Error("linear external field: this build has no CUDA backend; use the cpu backend");
}
}  // namespace rw::particles
