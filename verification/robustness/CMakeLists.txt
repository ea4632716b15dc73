# Robustness (issue 7): the hard scenes (verification/scenes/hard), bad input, determinism and
# atomic outputs.
ep1d_add_gtest(ep1d_robustness_tests
  SOURCES hard_scenes_test.cpp
  LABELS scheme robustness)
