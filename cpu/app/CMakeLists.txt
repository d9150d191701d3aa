add_executable(rotorwake main.cpp)
target_link_libraries(rotorwake PRIVATE rw_common rw_backend CLI11::CLI11 rw_warnings)
target_compile_definitions(rotorwake PRIVATE
  RW_GIT_REVISION="${RW_GIT_REVISION}" RW_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RW_VERSION="${PROJECT_VERSION}")
