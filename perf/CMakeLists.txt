# Benchmarks (Google Benchmark); each module contributes a perf/<module>.cmake.
file(GLOB perf_modules CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${perf_modules})
  include(${f})
endforeach()
