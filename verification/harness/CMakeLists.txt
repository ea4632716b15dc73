ep1d_add_gtest(ep1d_harness_tests
  SOURCES convergence_test.cpp
  LABELS unit convergence)
target_sources(ep1d_harness_tests PRIVATE golden_diff_test.cpp)
