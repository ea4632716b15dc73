// ep1d/harness/parallel.hpp — independent runs on a few worker threads (the campaign's runs share
// nothing: each scheme run owns its mesh and result).
#pragma once

#include <algorithm>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ep1d::harness {

/// Runs every job once on up to `threads` threads, in order of submission; the first exception
/// (in job order) is rethrown after all threads joined.
inline void run_parallel(std::vector<std::function<void()>>& jobs, unsigned threads) {
  std::vector<std::exception_ptr> errors(jobs.size());
  std::size_t next = 0;
  std::mutex m;
  const auto worker = [&] {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next == jobs.size()) return;
        k = next++;
      }
      try {
        jobs[k]();
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ep1d::harness
