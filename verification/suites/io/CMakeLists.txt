ep1d_add_gtest(ep1d_io_tests
  SOURCES model_json_test.cpp json_reader_test.cpp
  LABELS unit)
