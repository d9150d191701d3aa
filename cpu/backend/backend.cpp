#include "common/backend.hpp"

#include "common/error.hpp"

namespace rw {

std::string to_string(Backend b) { return b == Backend::cuda ? "cuda" : "cpu"; }

Backend resolve_backend(const std::string& requested) {
  const CudaDeviceInfo& info = cuda_device_info();
  if (requested == "cpu") return Backend::cpu;
  if (requested == "auto") return info.device_count > 0 ? Backend::cuda : Backend::cpu;
  if (requested == "cuda") {
    if (!info.compiled)
      throw Error("--backend cuda: this build of rotorwake has no CUDA backend (nvcc was not found "
                  "when it was configured); use --backend cpu");
    if (info.device_count == 0)
      throw Error("--backend cuda: no usable CUDA device (" + info.error + "); use --backend cpu");
    return Backend::cuda;
  }
  throw InputError("--backend " + requested + ": expected one of auto, cpu, cuda");
}

}  // namespace rw
