rw_add_test(acoustics_tests
  SOURCES anopp2_comparison_test.cpp rotating_point_source_test.cpp retarded_time_test.cpp
    interpolation_convergence_test.cpp panel_thickness_test.cpp noise_job_test.cpp
    spectrum_test.cpp surface_loading_test.cpp
  LIBS rw_acoustics)
