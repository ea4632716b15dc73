# Google Benchmark executables (built only with EP1D_BUILD_BENCHMARKS=ON; never run by ctest).
if(EP1D_BUILD_BENCHMARKS)
  add_executable(ep1d_exact_bench exact_bench.cpp)
  target_link_libraries(ep1d_exact_bench PRIVATE ep1d::lib benchmark::benchmark)
endif()
