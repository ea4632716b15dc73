ep1d_add_gtest(ep1d_cli_tests
  SOURCES cli_riemann_test.cpp
  LABELS unit riemann cli)
