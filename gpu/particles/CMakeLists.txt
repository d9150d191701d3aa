# CUDA backend of the vortex-particle engine. Kernels (.cu) see only common/ headers without Eigen
# or yaml-cpp; the engine itself is host C++ that reaches them through the .cuh drivers.
add_library(rw_particles_cuda STATIC pair_kernels.cu particle_ops.cu cuda_particle_engine.cpp
                                     linear_field.cpp)
target_link_libraries(rw_particles_cuda PUBLIC rw_common_headers rw_gpu_runtime CUDA::cudart
                      PRIVATE rw_warnings)
target_compile_options(rw_particles_cuda PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:-lineinfo -Xptxas=-v>)
set_target_properties(rw_particles_cuda PROPERTIES POSITION_INDEPENDENT_CODE ON)
