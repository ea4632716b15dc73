ep1d_add_gtest(ep1d_cli_tests
  SOURCES cli_riemann_test.cpp
  LABELS unit riemann cli)
# ep1d verify riemann: built-in cards, the Python example through the protocol, bad input.
ep1d_add_gtest(ep1d_cli_verify_tests
  SOURCES cli_verify_test.cpp
  LABELS unit riemann cli harness)
# ep1d help and the generated usage, and the suggestions for unknown options, commands and
# sub-commands, through the real executable.
ep1d_add_gtest(ep1d_cli_usage_tests
  SOURCES cli_usage_test.cpp
  LABELS unit cli)
# README.md's usage block is `ep1d help --markdown`, verbatim; on a difference the test prints the
# diff and the command that rewrites the block.
add_test(NAME cli.readme_usage
  COMMAND ${PROJECT_SOURCE_DIR}/ctest/check-readme-usage.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ep1d>)
set_tests_properties(cli.readme_usage PROPERTIES LABELS "cli" TIMEOUT 30)
# ep1d family check's stale-shortfall rule: judged over a whole tier with the default scheme only.
ep1d_add_gtest(ep1d_cli_family_tests
  SOURCES cli_family_test.cpp
  LABELS unit cli harness)
