// Shared helpers of the Google Benchmark suite: typed kernel views and the scene/variant tables of
// ep1d/harness/bench.hpp (the same configurations `ep1d bench` times with std::chrono).
#pragma once

#include <time.h>

#include <variant>

#include "ep1d/core/material.hpp"

namespace ep1d::bench {

/// The kernel view of a material whose EOS type is known (instantiates one EOS type, not three).
template <LinearEos E>
Medium<E> medium_of(const Material& m) {
  return Medium<E>{std::get<E>(m.eos), m.shear_modulus(), m.yield_strength(), m.has_strength()};
}

/// CPU time of the calling thread, ns (the machine is shared: wall time counts other processes too).
inline double thread_cpu_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * double(ts.tv_sec) + double(ts.tv_nsec);
}

}  // namespace ep1d::bench
