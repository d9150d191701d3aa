# Vortex-particle engine tests. Backend-parity tests are written once and instantiated for every
# backend (CUDA instances skip without a device); the CUDA driver test exists only in CUDA builds.
set(particle_test_sources test_kernels.cpp test_engine_parity.cpp test_vortex_rings.cpp
                          test_time_integration.cpp test_core_stability.cpp
                          test_wake_merging.cpp test_particle_tree.cpp)
if(RW_HAVE_CUDA)
  list(APPEND particle_test_sources test_cuda_pair_kernels.cpp)
endif()
rw_add_test(particle_tests SOURCES ${particle_test_sources}
            LIBS rw_particles rw_particles_reference)
