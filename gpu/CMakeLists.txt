# CUDA backend. Kernels are reached through plain-pointer driver functions declared in .cuh files,
# so nvcc never sees Eigen or yaml-cpp and host headers never include CUDA.
add_library(rw_gpu_runtime STATIC device_info.cu)
target_link_libraries(rw_gpu_runtime PUBLIC rw_common_headers CUDA::cudart)
set_target_properties(rw_gpu_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(module particles panel)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
