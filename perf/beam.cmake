# Beam benchmarks: time per dynamic BDF2 step (10/20/40 elements) and per steady solve.
add_executable(bench_beam ${CMAKE_CURRENT_LIST_DIR}/beam/bench_beam_step.cpp)
target_link_libraries(bench_beam PRIVATE rw_beam benchmark::benchmark rw_warnings)
