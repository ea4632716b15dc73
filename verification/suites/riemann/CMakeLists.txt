ep1d_add_gtest(ep1d_riemann_tests
  SOURCES riemann_family_test.cpp mhllcep_test.cpp hllce_test.cpp baseline_test.cpp hll_test.cpp rusanov_test.cpp
  LABELS unit riemann)
