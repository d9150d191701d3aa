rw_add_test(test_beam
  SOURCES test_wiener_milenkovic.cpp test_jacobian.cpp test_static_benchmarks.cpp test_rotating_frequencies.cpp
    test_bdf2_simply_supported.cpp test_blade_structure.cpp test_bo105_frequencies.cpp
    test_section_offsets.cpp test_beam_model_reader.cpp
    test_rotating_frame_dynamics.cpp
  LIBS rw_beam)
