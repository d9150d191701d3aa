// Linked only into builds without the CUDA backend.
#include "common/backend.hpp"

namespace rw {
const CudaDeviceInfo& cuda_device_info() {
  static const CudaDeviceInfo info{.compiled = false, .error = "built without CUDA"};
  return info;
}
}  // namespace rw
