# Acoustics benchmarks: Formulation 1A on the HART II microphone plane.
add_executable(acoustics_benchmarks ${CMAKE_CURRENT_LIST_DIR}/acoustics/hart2_plane_benchmark.cpp)
target_link_libraries(acoustics_benchmarks PRIVATE rw_acoustics benchmark::benchmark rw_warnings)
