# Vortex-particle engine: the OpenMP backend, the backend registry, and the FP64 reference sums the
# tests compare every backend against. The CUDA engine comes from gpu/particles when it is built.
add_library(rw_particles STATIC particle_types.cpp cpu_particle_engine.cpp pair_interactions.cpp
                                cpu_particle_diagnostics.cpp linear_field.cpp wake_merging.cpp
                                vorticity_relaxation.cpp particle_tree.cpp
                                far_nodes.cpp morton_order.cpp)
target_link_libraries(rw_particles PUBLIC rw_common rw_backend OpenMP::OpenMP_CXX
                      PRIVATE rw_warnings)
# a*b+c fused into FMA in the pair loops (ISO C++ mode would otherwise forbid contraction) and sqrt
# without errno, so the loops vectorise; no reassociation, no -ffast-math.
set_source_files_properties(pair_interactions.cpp particle_tree.cpp far_nodes.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-fno-math-errno")
if(RW_HAVE_CUDA)
  target_link_libraries(rw_particles PUBLIC rw_particles_cuda)
else()
  target_sources(rw_particles PRIVATE cuda_absent.cpp)
endif()

add_library(rw_particles_reference STATIC reference_biot_savart.cpp)
target_link_libraries(rw_particles_reference PUBLIC rw_common PRIVATE rw_warnings)
