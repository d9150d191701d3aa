# Panel-method benchmarks: Caradonna-Tung hover, seconds per revolution versus particle count and
# the share of time per kernel, on the CPU (OpenMP) and, where a device exists, on CUDA.
add_executable(bench_panel ${CMAKE_CURRENT_LIST_DIR}/panel/bench_caradonna_tung.cpp)
target_link_libraries(bench_panel PRIVATE rw_panel benchmark::benchmark rw_warnings)
target_include_directories(bench_panel PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(bench_panel PRIVATE RW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The documented finer validation run (not a benchmark, not a test).
add_executable(validate_caradonna_tung ${CMAKE_CURRENT_LIST_DIR}/panel/validate_caradonna_tung.cpp)
target_link_libraries(validate_caradonna_tung PRIVATE rw_panel rw_warnings)
target_include_directories(validate_caradonna_tung PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(validate_caradonna_tung PRIVATE RW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Throughput of the blade lattice's field at the particles (OpenMP), in segment-particle pairs/s.
add_executable(bench_segment_field ${CMAKE_CURRENT_LIST_DIR}/panel/bench_segment_field.cpp)
target_link_libraries(bench_segment_field PRIVATE rw_panel benchmark::benchmark rw_warnings)
target_include_directories(bench_segment_field PRIVATE ${CMAKE_SOURCE_DIR})
