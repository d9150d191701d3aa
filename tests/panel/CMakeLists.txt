rw_add_test(rw_panel_tests
  SOURCES test_vortex_segment.cpp test_camber_line.cpp test_steady_wing.cpp
  LIBS rw_panel)
target_include_directories(rw_panel_tests PRIVATE ${CMAKE_SOURCE_DIR})
