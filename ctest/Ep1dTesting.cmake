# ep1d test registration: one function per kind of test, so labels, timeouts and discovery are
# uniform. Labels (the CI tiers): unit riemann exact scheme scenes convergence golden cli robustness slow
# fuzz (fuzz: only in the `fuzz` preset's build, verification/fuzz).
#   ctest --preset fast     everything but `slow` (pre-commit; <= 60 s on 2 cores)
#   ctest --preset release  the full suite (the README's test command)
include(GoogleTest)

set(EP1D_SCENES_DIR ${PROJECT_SOURCE_DIR}/verification/scenes)
set(EP1D_GOLDEN_DIR ${PROJECT_SOURCE_DIR}/golden)

# ep1d_add_gtest(<target> SOURCES <files...> LABELS <labels...> [TIMEOUT <seconds>])
# A GoogleTest executable linked against the library and the shared test support; its tests are
# discovered at test time (DISCOVERY_MODE PRE_TEST), so building never runs them.
function(ep1d_add_gtest target)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ep1d::lib ep1d_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    EP1D_SCENES_DIR="${EP1D_SCENES_DIR}" EP1D_GOLDEN_DIR="${EP1D_GOLDEN_DIR}"
    EP1D_CLI="$<TARGET_FILE:ep1d>")
  add_dependencies(${target} ep1d)
  gtest_discover_tests(${target}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 30
    TEST_LIST ${target}_TESTS
    PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  # Labels: gtest_discover_tests (CMake 3.25) flattens a list-valued LABELS property, so the labels
  # are set by a second CTest include file that runs after discovery, on the discovered test list.
  set(label_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake)
  file(WRITE ${label_file}
    "if(DEFINED ${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_file})
endfunction()

# ep1d_add_cli_test(<name> COMMAND <args...> LABELS <labels...> [WILL_FAIL] [PASS_REGEX r] [TIMEOUT s])
# Runs the ep1d executable itself; for end-to-end checks of a command's contract.
function(ep1d_add_cli_test name)
  cmake_parse_arguments(ARG "WILL_FAIL" "TIMEOUT;PASS_REGEX" "COMMAND;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_test(NAME ${name} COMMAND $<TARGET_FILE:ep1d> ${ARG_COMMAND} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  if(ARG_WILL_FAIL)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
  if(ARG_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_PASS_REGEX}")
  endif()
endfunction()
