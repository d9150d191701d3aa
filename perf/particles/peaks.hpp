#pragma once
// FP32 FMA peaks measured in the benchmark's own process, so a throughput is always quoted as a
// fraction of what this machine (this card, these cores, their current clocks) can do.
namespace rw::particles::perf {

// All OpenMP threads running independent FMA chains on the widest vectors this CPU has; FLOP/s
// counting one FMA as 2 flops. Measured once per process.
double cpu_fp32_peak_flops();

// The same on the CUDA device (every SM, dependent-free FFMA chains); 0 without CUDA.
double gpu_fp32_peak_flops();

}  // namespace rw::particles::perf
