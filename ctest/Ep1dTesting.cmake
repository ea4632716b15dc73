# ep1d test registration: one function per kind of test, so labels, timeouts and discovery are
# uniform. Labels (the CI tiers): unit riemann exact scheme scenes convergence golden cli robustness slow
# fuzz (fuzz: only in the `fuzz` preset's build, verification/fuzz).
#   ctest --preset fast     everything but `slow` (pre-commit; <= 60 s on 2 cores)
#   ctest --preset release  the full suite (the README's test command)
include(GoogleTest)

# Per-test timeouts from measured cost: ctest/test-costs.cmake (ctest/measure-test-costs.py) holds
# every test's wall time in ms; a test's TIMEOUT is max(30 s, 6 x its cost) x EP1D_TIMEOUT_SCALE
# (1 for release builds; the sanitizer preset sets 10, its code being ~5-10x slower). A test with
# no measured cost keeps its registration's default.
set(EP1D_TIMEOUT_SCALE 1 CACHE STRING "Multiplier of the measured-cost test timeouts (10 for sanitizer builds)")
set(EP1D_TEST_COSTS_FILE ${PROJECT_SOURCE_DIR}/ctest/test-costs.cmake)
include(${EP1D_TEST_COSTS_FILE} OPTIONAL)

# ep1d_timeout_from_cost(<cost_ms> <scale> <out_var>): the rule above (CMake and CTest scripts).
set(EP1D_TIMEOUT_RULE [=[
function(ep1d_timeout_from_cost cost_ms scale out)
  math(EXPR t "(6 * ${cost_ms} + 999) / 1000")
  if(t LESS 30)
    set(t 30)
  endif()
  math(EXPR t "${t} * ${scale}")
  set(${out} ${t} PARENT_SCOPE)
endfunction()
]=])
cmake_language(EVAL CODE "${EP1D_TIMEOUT_RULE}")

set(EP1D_SCENES_DIR ${PROJECT_SOURCE_DIR}/verification/scenes)
set(EP1D_GOLDEN_DIR ${PROJECT_SOURCE_DIR}/golden)
set(EP1D_FAMILIES_DIR ${PROJECT_SOURCE_DIR}/verification/families)

# ep1d_add_gtest(<target> SOURCES <files...> LABELS <labels...> [TIMEOUT <seconds>])
# A GoogleTest executable linked against the library and the shared test support; its tests are
# discovered at test time (DISCOVERY_MODE PRE_TEST), so building never runs them.
function(ep1d_add_gtest target)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ep1d::harness ep1d_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    EP1D_SCENES_DIR="${EP1D_SCENES_DIR}" EP1D_GOLDEN_DIR="${EP1D_GOLDEN_DIR}" EP1D_FAMILIES_DIR="${EP1D_FAMILIES_DIR}"
    EP1D_CLI="$<TARGET_FILE:ep1d>")
  add_dependencies(${target} ep1d)
  # NO_PRETTY_VALUES: named parameter instances keep their names (CMake 3.25 would otherwise append
  # "# GetParam() = <bytes of the parameter>", which holds pointers and changes from run to run).
  gtest_discover_tests(${target}
    DISCOVERY_MODE PRE_TEST
    NO_PRETTY_VALUES
    DISCOVERY_TIMEOUT 30
    TEST_LIST ${target}_TESTS
    PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  # Labels: gtest_discover_tests (CMake 3.25) flattens a list-valued LABELS property, so the labels
  # are set by a second CTest include file that runs after discovery, on the discovered test list.
  # The same file applies the measured-cost timeouts.
  set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${label_file}
    "if(DEFINED ${target}_TESTS)\n"
    "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
    "  include(\"${EP1D_TEST_COSTS_FILE}\" OPTIONAL)\n"
    "${EP1D_TIMEOUT_RULE}"
    "  foreach(t IN LISTS ${target}_TESTS)\n"
    "    if(DEFINED \"EP1D_COST_\${t}\")\n"
    "      ep1d_timeout_from_cost(\${EP1D_COST_\${t}} ${EP1D_TIMEOUT_SCALE} to)\n"
    "      set_tests_properties(\"\${t}\" PROPERTIES TIMEOUT \${to})\n"
    "    endif()\n"
    "  endforeach()\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
endfunction()

# ep1d_add_cli_test(<name> COMMAND <args...> LABELS <labels...> [EXIT_CODE n] [PASS_REGEX r] [TIMEOUT s])
# Runs the ep1d executable itself; for end-to-end checks of a command's contract. EXIT_CODE pins the
# exit code (README: 1 a check failed, 2 bad input, 3 a blow-up) through ctest/expect-exit.sh, so a
# test of bad input cannot pass on some other failure.
function(ep1d_add_cli_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;PASS_REGEX;EXIT_CODE" "COMMAND;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  if(DEFINED ARG_EXIT_CODE)
    add_test(NAME ${name} COMMAND ${PROJECT_SOURCE_DIR}/ctest/expect-exit.sh ${ARG_EXIT_CODE} $<TARGET_FILE:ep1d>
             ${ARG_COMMAND} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:ep1d> ${ARG_COMMAND} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  if(DEFINED "EP1D_COST_${name}")
    ep1d_timeout_from_cost(${EP1D_COST_${name}} ${EP1D_TIMEOUT_SCALE} ARG_TIMEOUT)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  if(ARG_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_PASS_REGEX}")
  endif()
endfunction()
