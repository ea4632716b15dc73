# Robustness: the hard scenes (verification/scenes/hard), bad input, determinism and
# atomic outputs.
# Each test < 1 s here (the Wilkins-walls run ~2 s); TIMEOUT 180 leaves room for the checked preset
# (ASan + UBSan at -O1).
ep1d_add_gtest(ep1d_robustness_tests
  SOURCES hard_scenes_test.cpp
  LABELS scheme robustness
  TIMEOUT 180)
# Bad input through the real `ep1d run` / `ep1d riemann` (exit 2, file + JSON path + expectation,
# nothing written), determinism and atomic outputs.
ep1d_add_gtest(ep1d_robustness_io_tests
  SOURCES bad_input_test.cpp determinism_test.cpp
  LABELS robustness cli)
# The N = 20000 piston (~90 s of CPU) and the stability report (every hard scene): slow tier.
ep1d_add_gtest(ep1d_robustness_slow_tests
  SOURCES fine_piston_test.cpp stability_report_test.cpp
  LABELS scheme robustness slow
  TIMEOUT 900)
