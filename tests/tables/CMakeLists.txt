# C81 airfoil tables: reading (both shipped tables and malformed ones) and interpolation.
rw_add_test(rw_tables_tests
  SOURCES test_c81_reader.cpp test_c81_errors.cpp test_airfoil_interpolation.cpp
  LIBS rw_common)
