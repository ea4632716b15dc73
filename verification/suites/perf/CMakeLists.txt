# Performance checks that can fail.
# The step loop allocates nothing: a counting global operator new in this executable only (fast).
ep1d_add_gtest(ep1d_perf_allocation_tests
  SOURCES allocation_test.cpp
  LABELS unit scheme perf)
# The bench configurations are what their names say; the performance page reads the callgrind JSON.
ep1d_add_gtest(ep1d_perf_bench_config_tests
  SOURCES bench_config_test.cpp
  LABELS unit harness perf)
# ep1d bench: a bad option is an input error (fast); the quick run end to end (~15 s: slow).
ep1d_add_cli_test(cli_bench_bad_option COMMAND bench --cells 400 LABELS cli perf EXIT_CODE 2)
ep1d_add_cli_test(cli_bench_quick COMMAND bench --quick --out ${CMAKE_CURRENT_BINARY_DIR}/bench.json
  LABELS cli perf slow TIMEOUT 300 PASS_REGEX "Scheme: flatness in N")
# Instructions per cell-step of `ep1d run piston.json --cells 400` under callgrind, bounded by the
# authors' anchor (5000): a regression check, not the 1000 target. Needs valgrind
# (ctest/install-deps.sh); ~1-2 min under callgrind, hence slow.
find_program(EP1D_VALGRIND valgrind)
if(EP1D_VALGRIND)
  add_test(NAME perf_callgrind_cell_step_piston_400
    COMMAND ${PROJECT_SOURCE_DIR}/ctest/callgrind-cell-step.sh --ep1d $<TARGET_FILE:ep1d> --max 5000
            --out ${CMAKE_CURRENT_BINARY_DIR}/callgrind.json 400
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(perf_callgrind_cell_step_piston_400 PROPERTIES LABELS "perf;slow" TIMEOUT 900)
endif()
