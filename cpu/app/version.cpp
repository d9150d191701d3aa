#include <omp.h>

#include <sstream>

#include "commands.hpp"
#include "common/backend.hpp"
#include "rw_revision.hpp"

namespace rw::app {

std::string version_text() {
  const CudaDeviceInfo& cuda = cuda_device_info();
  std::ostringstream out;
  out << "rotorwake " << RW_VERSION << " (revision " << RW_GIT_REVISION << ", " << RW_BUILD_TYPE
      << " build)\n";
  out << "backends: cpu (OpenMP, " << omp_get_max_threads() << " threads)";
  if (cuda.compiled) out << ", cuda";
  out << "\n";
  if (!cuda.compiled)
    out << "CUDA device: none (built without CUDA)\n";
  else if (cuda.device_count == 0)
    out << "CUDA device: none (" << cuda.error << ")\n";
  else
    out << "CUDA device: " << cuda.name << " (compute " << cuda.compute_major << "."
        << cuda.compute_minor << ", " << cuda.multiprocessors << " SMs, " << cuda.memory_gib
        << " GiB), " << cuda.device_count << " device(s)\n";
  return out.str();
}

}  // namespace rw::app
