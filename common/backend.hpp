#pragma once
// Which compute backend runs the aerodynamic kernels, and what CUDA device (if any) is there.
#include <string>

namespace rw {

enum class Backend { cpu, cuda };

std::string to_string(Backend b);

struct CudaDeviceInfo {
  bool compiled = false;  // the CUDA backend is part of this build
  int device_count = 0;
  std::string name;  // device 0
  int compute_major = 0, compute_minor = 0;
  int multiprocessors = 0;
  double memory_gib = 0.0;
  std::string error;  // why no device is usable, when device_count == 0
};

// Queried once; provided by the CUDA runtime library, or by a build without CUDA.
const CudaDeviceInfo& cuda_device_info();

// "auto" picks cuda when a device is present, else cpu; "cuda" without a device is an Error that
// says why. Unknown names are an InputError.
Backend resolve_backend(const std::string& requested);

}  // namespace rw
