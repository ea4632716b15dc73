# The test suites: one folder per component of the physics library (core, io, riemann, exact,
# scheme: solver/src/<component>), one for the harness library (harness: verification/harness)
# and one for the CLI (cli), plus the cross-cutting robustness and performance checks. Each folder's
# CMakeLists.txt registers its GoogleTest executables and CLI tests (ctest/Ep1dTesting.cmake).
add_library(ep1d_test_support INTERFACE)
target_include_directories(ep1d_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

foreach(component core io riemann exact scheme harness cli robustness perf)
  add_subdirectory(${component})
endforeach()

# The three floors of the include graph (CLI -> harness -> solver): no include reaches up.
add_test(NAME layout.include_floors COMMAND ${PROJECT_SOURCE_DIR}/ctest/check-include-floors.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.include_floors PROPERTIES LABELS "unit" TIMEOUT 30)
