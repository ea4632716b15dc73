# Performance checks that can fail (issue 8).
# The step loop allocates nothing: a counting global operator new in this executable only (fast).
ep1d_add_gtest(ep1d_perf_allocation_tests
  SOURCES allocation_test.cpp
  LABELS unit scheme perf)
# Instructions per cell-step of `ep1d run piston.json --cells 400` under callgrind, bounded by the
# authors' anchor (5000; issue 8): a regression check, not the 1000 target. Needs valgrind
# (ctest/install-deps.sh); ~1-2 min under callgrind, hence slow.
find_program(EP1D_VALGRIND valgrind)
if(EP1D_VALGRIND)
  add_test(NAME perf_callgrind_cell_step_piston_400
    COMMAND ${PROJECT_SOURCE_DIR}/ctest/callgrind-cell-step.sh --ep1d $<TARGET_FILE:ep1d> --max 5000
            --out ${CMAKE_CURRENT_BINARY_DIR}/callgrind.json 400
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(perf_callgrind_cell_step_piston_400 PROPERTIES LABELS "perf;slow" TIMEOUT 900)
endif()
