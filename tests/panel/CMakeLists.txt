# Fast checks (kernels, geometry, steady wings, driver) and the unsteady verification (Wagner,
# coarse Caradonna-Tung, backend parity); a few minutes on one core in Release.
rw_add_test(rw_panel_tests
  SOURCES test_vortex_segment.cpp test_camber_line.cpp test_geometry.cpp test_steady_wing.cpp
          test_wagner.cpp test_run_rigid.cpp test_backend_parity.cpp test_rotor_solver.cpp test_momentum_inflow.cpp
          test_surface_crossing.cpp test_section_loads.cpp test_shared_edges.cpp
          test_field_kernel.cpp test_step_worker.cpp test_section_moment.cpp
          test_segment_clusters.cpp
  LIBS rw_panel)
target_include_directories(rw_panel_tests PRIVATE ${CMAKE_SOURCE_DIR})
# The Caradonna-Tung hover runs are the longest (about 40 s each on one core): their own binary,
# so CTest runs them in parallel with the rest.
rw_add_test(rw_panel_hover_tests SOURCES test_caradonna_tung.cpp test_forward_flight.cpp LIBS rw_panel)
target_include_directories(rw_panel_hover_tests PRIVATE ${CMAKE_SOURCE_DIR})
