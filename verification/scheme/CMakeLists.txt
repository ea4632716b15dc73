# The Lagrangian scheme and the paper's scenes (issue 4).
ep1d_add_gtest(ep1d_scheme_tests
  SOURCES reconstruction_test.cpp conservation_test.cpp
  LABELS scheme)
