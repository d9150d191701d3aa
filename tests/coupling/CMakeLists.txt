rw_add_test(coupling_tests
  SOURCES load_transfer_test.cpp trim_controller_test.cpp periodicity_monitor_test.cpp
          checkpoint_test.cpp acoustic_sources_test.cpp blade_mapping_test.cpp
          coupled_run_test.cpp aeroelastic_solver_test.cpp restart_io_test.cpp
          periodicity_run_test.cpp coupling_time_step_test.cpp trim_jacobian_test.cpp
          control_move_test.cpp
  LIBS rw_coupling)
