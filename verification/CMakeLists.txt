# verification/: the harness library (harness/), the ep1d CLI (cli/), the test suites (suites/,
# mirroring solver/src and the harness), the Google Benchmark suite (bench/), the libFuzzer
# targets (fuzz/), and the data they run: scenes/ and families/.
add_subdirectory(harness)
add_subdirectory(cli)

# The fuzz build (the `fuzz` preset: clang, sanitizers, libFuzzer) builds only the fuzz targets
# beside the libraries and the CLI.
option(EP1D_FUZZ "Build the libFuzzer targets (verification/fuzz) instead of the test suites" OFF)
if(EP1D_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

if(EP1D_BUILD_TESTS)
  add_subdirectory(suites)
endif()
add_subdirectory(bench)
