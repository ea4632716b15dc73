# The exact Riemann solver: published tables (Toro's Euler tests, the copper piston, Wilkins),
# internal consistency on seeded random problems, and MHLLCEP/HLLCE exactness with exact-shock speeds.
ep1d_add_gtest(ep1d_exact_tests
  SOURCES exact_published_test.cpp exact_consistency_test.cpp exact_shock_test.cpp
  LABELS exact)
