// Linked into builds without CUDA: there is no device peak to measure.
#include "perf/particles/peaks.hpp"

namespace rw::particles::perf {
double gpu_fp32_peak_flops() { return 0.0; }
}  // namespace rw::particles::perf
