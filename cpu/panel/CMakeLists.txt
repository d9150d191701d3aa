# Unsteady panel method with vortex-particle wake (issue 4).
add_library(rw_panel STATIC
  camber_line.cpp spacing.cpp blade_geometry.cpp rotor_kinematics.cpp surface_panels.cpp
  surface_crossing.cpp wake_diagnosis.cpp rotor_vtk.cpp shared_edges.cpp
  panel_kernels_cpu.cpp panel_system.cpp near_wake.cpp section_loads.cpp rotor_solver.cpp
  near_wake_release.cpp rotor_solver_advance.cpp rotor_solver_backend.cpp c81_polars.cpp momentum_inflow.cpp
  run_rigid.cpp step_worker.cpp segment_clusters.cpp)
target_link_libraries(rw_panel PUBLIC rw_common rw_backend rw_particles PRIVATE rw_warnings)
# The segment-field sums: a*b+c fused into FMA (ISO C++ mode would otherwise forbid contraction),
# sqrt without errno, and no FP traps assumed (without it GCC sinks the divisions of the pair
# forms behind their zero-contribution selects and, lacking AVX-512 masks, will not if-convert
# them, so the AVX2 and SSE2 clones stay scalar). None changes a value; no reassociation, no
# -ffast-math.
set_source_files_properties(panel_kernels_cpu.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=fast;-fno-math-errno;-fno-trapping-math")
if(RW_HAVE_CUDA)
  target_link_libraries(rw_panel PUBLIC rw_panel_cuda)
else()
  target_sources(rw_panel PRIVATE cuda_absent.cpp)
endif()
