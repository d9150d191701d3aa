# Vortex-particle engine benchmarks: pair throughput versus N for the OpenMP backend and (in CUDA
# builds) the CUDA kernels, each beside the FP32 FMA peak measured in the same process; full
# right-hand side and transfer times of the CUDA engine; the relaxation's cost in a step. Usage and
# results: perf/README.md.
set(bench_particles_sources
  ${CMAKE_CURRENT_LIST_DIR}/particles/bench_cpu_pairs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particles/bench_cpu_tree.cpp
  ${CMAKE_SOURCE_DIR}/tests/io/vtp_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particles/bench_relaxation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particles/cpu_fma_peak.cpp)
if(RW_HAVE_CUDA)
  list(APPEND bench_particles_sources
    ${CMAKE_CURRENT_LIST_DIR}/particles/bench_cuda_pairs.cpp
    ${CMAKE_CURRENT_LIST_DIR}/particles/bench_cuda_engine.cpp
    ${CMAKE_CURRENT_LIST_DIR}/particles/gpu_fma_peak.cu)
else()
  list(APPEND bench_particles_sources ${CMAKE_CURRENT_LIST_DIR}/particles/cpu_gpu_peak_absent.cpp)
endif()
add_executable(bench_particles ${bench_particles_sources})
target_include_directories(bench_particles PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(bench_particles PRIVATE rw_particles benchmark::benchmark
                      benchmark::benchmark_main rw_warnings)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/particles/cpu_fma_peak.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast")
