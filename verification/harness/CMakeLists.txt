# The verification harness (solver/src/harness): the order engine, the golden differ, and the
# campaign-level checks built on them — Table 5.1 and the goldens of every scene.
ep1d_add_gtest(ep1d_harness_tests
  SOURCES convergence_test.cpp golden_diff_test.cpp reference_test.cpp
  LABELS unit convergence)

# ---- Table 5.1 (paper section 5.1) --------------------------------------------------------------
# The refinement ladders run once each, as CTest fixtures; the assertions read their JSON.
set(EP1D_STUDIES_DIR ${CMAKE_BINARY_DIR}/studies)
file(MAKE_DIRECTORY ${EP1D_STUDIES_DIR})
ep1d_add_cli_test(convergence.accuracy.ladder-2000
  COMMAND converge verification/scenes/accuracy.json --cells 50,100,200,400,800 --reference-cells 2000
          --out ${EP1D_STUDIES_DIR}/accuracy-2000.json
  LABELS convergence TIMEOUT 300)
set_tests_properties(convergence.accuracy.ladder-2000 PROPERTIES FIXTURES_SETUP accuracy_2000 RUN_SERIAL TRUE)
ep1d_add_cli_test(convergence.accuracy.ladder-8000
  COMMAND converge verification/scenes/accuracy.json --cells 50,100,200,400,800 --reference-cells 8000
          --out ${EP1D_STUDIES_DIR}/accuracy-8000.json
  LABELS convergence slow TIMEOUT 900)
set_tests_properties(convergence.accuracy.ladder-8000 PROPERTIES FIXTURES_SETUP accuracy_8000 RUN_SERIAL TRUE)

ep1d_add_gtest(ep1d_table51_tests
  SOURCES table51_test.cpp
  LABELS convergence)
target_compile_definitions(ep1d_table51_tests PRIVATE EP1D_STUDIES_DIR="${EP1D_STUDIES_DIR}")
# Every Table 5.1 test needs the N = 2000 ladder; the finer-reference tests skip when it is absent.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/table51_fixtures.cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/table51_fixtures.cmake
  "if(DEFINED ep1d_table51_tests_TESTS)\n  set_tests_properties(\${ep1d_table51_tests_TESTS} PROPERTIES FIXTURES_REQUIRED accuracy_2000)\nendif()\n")

