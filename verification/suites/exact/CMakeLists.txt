# The exact Riemann solver: published tables (Toro's Euler tests, the copper piston, Wilkins),
# internal consistency on seeded random problems, MHLLCEP/HLLCE exactness with exact-shock speeds,
# states within round-off of each other (and separating ones), and the paper's scenes run with the
# exact solver and the exact-shock speeds.
ep1d_add_gtest(ep1d_exact_tests
  SOURCES exact_published_test.cpp exact_consistency_test.cpp exact_shock_test.cpp exact_roundoff_test.cpp
          exact_scenes_test.cpp
  LABELS exact)
# White-box tests of the wave curves (SideCurve, sound_speed2) read the exact solver's private header.
target_include_directories(ep1d_exact_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src/exact)
