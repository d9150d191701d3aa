#include <cuda_runtime.h>

#include <string>

#include "common/backend.hpp"

namespace rw {

const CudaDeviceInfo& cuda_device_info() {
  static const CudaDeviceInfo info = [] {
    CudaDeviceInfo i;
    i.compiled = true;
    int count = 0;
    const cudaError_t err = cudaGetDeviceCount(&count);
    if (err != cudaSuccess) {
      i.error = (err == cudaErrorInsufficientDriver || err == cudaErrorNoDevice)
                    ? std::string("no NVIDIA GPU or driver on this machine: ") + cudaGetErrorString(err)
                    : std::string(cudaGetErrorString(err));
      cudaGetLastError();  // clear the sticky error so later queries start clean
      return i;
    }
    if (count == 0) {
      i.error = "no CUDA device found";
      return i;
    }
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) {
      i.error = "cannot read the properties of device 0";
      return i;
    }
    i.device_count = count;
    i.name = prop.name;
    i.compute_major = prop.major;
    i.compute_minor = prop.minor;
    i.multiprocessors = prop.multiProcessorCount;
    i.memory_gib = double(prop.totalGlobalMem) / (1024.0 * 1024.0 * 1024.0);
    return i;
  }();
  return info;
}

}  // namespace rw
