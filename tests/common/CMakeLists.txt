rw_add_test(common_tests
  SOURCES yaml_reader_test.cpp case_reader_test.cpp run_directory_test.cpp progress_test.cpp
  LIBS rw_common)
