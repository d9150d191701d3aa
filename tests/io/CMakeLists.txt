# Output writers: VTK XML PolyData (.vtp) and time-series index (.pvd), CSV.
# The VTK conformance test runs Debian's python3-vtk9 through /usr/bin/python3 and skips without it.
rw_add_test(rw_io_tests
  SOURCES vtp_parser.cpp test_vtk_writer.cpp test_vtk_conformance.cpp test_pvd_index.cpp
          test_csv_writer.cpp
  LIBS rw_common)
