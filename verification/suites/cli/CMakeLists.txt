ep1d_add_gtest(ep1d_cli_tests
  SOURCES cli_riemann_test.cpp
  LABELS unit riemann cli)
# ep1d help and the generated usage, and the suggestions for unknown options, commands and
# sub-commands, through the real executable.
ep1d_add_gtest(ep1d_cli_usage_tests
  SOURCES cli_usage_test.cpp
  LABELS unit cli)
