# The verification suite mirrors solver/src: one folder per library component, each with its own
# CMakeLists.txt registering its GoogleTest executables (ctest/Ep1dTesting.cmake).
add_library(ep1d_test_support INTERFACE)
target_include_directories(ep1d_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

# The fuzz build (the `fuzz` preset: clang, sanitizers, libFuzzer) builds only the fuzz targets.
option(EP1D_FUZZ "Build the libFuzzer targets (verification/fuzz) instead of the test suites" OFF)
if(EP1D_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

foreach(component core io riemann exact scheme harness app robustness bench perf)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
