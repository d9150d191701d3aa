add_library(rw_app STATIC run_command.cpp check_command.cpp noise_command.cpp version.cpp solve.cpp)
target_link_libraries(rw_app PUBLIC rw_common rw_backend rw_panel rw_acoustics rw_coupling PRIVATE rw_warnings)
add_dependencies(rw_app rw_revision)
target_include_directories(rw_app PRIVATE ${RW_GENERATED_DIR})
target_compile_definitions(rw_app PRIVATE
  RW_BUILD_TYPE="${CMAKE_BUILD_TYPE}" RW_VERSION="${PROJECT_VERSION}")

add_executable(rotorwake main.cpp)
target_link_libraries(rotorwake PRIVATE rw_app CLI11::CLI11 rw_warnings)
