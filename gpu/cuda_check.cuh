#pragma once
// One error macro for every CUDA call: throws rw::Error naming the call, CUDA's message and file:line.
#include <cuda_runtime.h>

#include <string>

#include "common/error.hpp"

namespace rw::cuda {
[[noreturn]] inline void throw_cuda_error(cudaError_t err, const char* call, const char* file, int line) {
  throw rw::Error(std::string("CUDA error in ") + call + ": " + cudaGetErrorString(err) + " (" +
                  file + ":" + std::to_string(line) + ")");
}
}  // namespace rw::cuda

#define RW_CUDA_CHECK(call)                                                         \
  do {                                                                              \
    const cudaError_t rw_err_ = (call);                                             \
    if (rw_err_ != cudaSuccess) ::rw::cuda::throw_cuda_error(rw_err_, #call, __FILE__, __LINE__); \
  } while (0)

// After every kernel launch: launch-configuration errors surface here, not at the next sync.
#define RW_CUDA_CHECK_LAUNCH() RW_CUDA_CHECK(cudaGetLastError())
