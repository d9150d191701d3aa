# Backend selection. The CUDA device query comes from gpu/ when the CUDA backend is built,
# otherwise from cuda_absent.cpp, so no code path needs preprocessor switches.
add_library(rw_backend STATIC backend.cpp)
target_link_libraries(rw_backend PUBLIC rw_common PRIVATE rw_warnings)
if(RW_HAVE_CUDA)
  target_link_libraries(rw_backend PUBLIC rw_gpu_runtime)
else()
  target_sources(rw_backend PRIVATE cuda_absent.cpp)
endif()
