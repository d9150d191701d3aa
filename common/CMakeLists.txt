# Code both backends share: types, per-pair kernel math (header-only, __host__ __device__),
# case and table input, output writers. Host-only sources end in .cpp and form rw_common.
file(GLOB rw_common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rw_common STATIC ${rw_common_sources})
target_include_directories(rw_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rw_common
  PUBLIC yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  PRIVATE rw_warnings)
set_target_properties(rw_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Where the program finds its plotting helpers (the source tree's scripts/).
target_compile_definitions(rw_common PRIVATE RW_SCRIPTS_DIR="${CMAKE_SOURCE_DIR}/scripts")

# Header-only view of common/ for CUDA translation units (no yaml-cpp, no Eigen in nvcc).
add_library(rw_common_headers INTERFACE)
target_include_directories(rw_common_headers INTERFACE ${CMAKE_SOURCE_DIR})
