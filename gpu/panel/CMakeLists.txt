# CUDA backend of the panel kernels: kernels in .cu (no Eigen), the host class in .cpp.
add_library(rw_panel_cuda STATIC panel_kernels.cu cuda_panel_kernels.cpp)
target_link_libraries(rw_panel_cuda PUBLIC rw_gpu_runtime CUDA::cudart PRIVATE rw_warnings)
set_target_properties(rw_panel_cuda PROPERTIES POSITION_INDEPENDENT_CODE ON)
