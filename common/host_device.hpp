#pragma once
// Marks per-pair physics that both backends compile: nvcc sees __host__ __device__, the host
// compiler sees a plain inline function. One source of truth for CPU and GPU arithmetic.
#if defined(__CUDACC__)
#define RW_HD __host__ __device__ __forceinline__
#else
#define RW_HD inline
#endif
