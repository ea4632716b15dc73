# libFuzzer targets, built only in the `fuzz` preset (clang, EP1D_FUZZ=ON: everything is
# compiled with -fsanitize=fuzzer-no-link,address,undefined; the targets link libFuzzer's main).
# Each target runs as a CTest test with label `fuzz` for a bounded time over its committed corpus
# (corpus/<target>/, copied to a scratch folder so that new inputs are not written into the tree).
set(EP1D_FUZZ_SECONDS 60 CACHE STRING "libFuzzer -max_total_time per fuzz test")

function(ep1d_add_fuzzer target)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ep1d::lib)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  if(ARG_DEFINITIONS)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
  endif()
  set(seed ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${ARG_CORPUS})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${target})
  # -timeout: one input may not take more than 10 s; -rss_limit_mb: 2 GB; -print_final_stats for
  # the log. A crash, a leak, a UBSan report or an invariant violation fails the test.
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
            sh -c "rm -rf '${work}' && mkdir -p '${work}' && cp -R '${seed}/.' '${work}/' && exec '$<TARGET_FILE:${target}>' -max_total_time=${EP1D_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix='${CMAKE_CURRENT_BINARY_DIR}/${target}-' '${work}'")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

ep1d_add_fuzzer(fuzz_scene SOURCES fuzz_scene.cpp CORPUS scene)
foreach(solver mhllcep hllce exact)
  ep1d_add_fuzzer(fuzz_riemann_${solver} SOURCES fuzz_riemann.cpp CORPUS riemann DEFINITIONS EP1D_FUZZ_SOLVER=${solver})
endforeach()
