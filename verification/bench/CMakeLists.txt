# Google Benchmark executables (built with EP1D_BUILD_BENCHMARKS=ON, the default; never run by ctest).
#   ep1d_riemann_bench         MHLLCEP / HLLCE x wave-speed strategy x state (ns per call)
#   ep1d_reconstruction_bench  WENO3 variants; closed-form vs dense characteristic projection
#   ep1d_eos_bench             pressure, internal_energy, elastic_sound_speed2
#   ep1d_scheme_bench          one SSPRK3 step, counter ns_per_cell_step, at several N and configurations
#   ep1d_exact_bench           the exact solver, shock-only and with fans
# The headline figures of the same configurations: `ep1d bench` (verification/harness/src/bench.cpp).
if(EP1D_BUILD_BENCHMARKS)
  foreach(b exact riemann reconstruction eos scheme)
    add_executable(ep1d_${b}_bench ${b}_bench.cpp)
    target_link_libraries(ep1d_${b}_bench PRIVATE ep1d::harness benchmark::benchmark)
  endforeach()
endif()
