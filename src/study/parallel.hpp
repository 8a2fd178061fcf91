#pragma once
// Internal: the studies' one way of running independent tasks on several threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace airplane::study_detail {

/// The threads to use for `tasks` tasks when `requested` were asked for (0: all cores).
inline int thread_count(int requested, std::size_t tasks) {
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int n = requested > 0 ? requested : hw;
  return std::max(1, static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(n), tasks)));
}

/// Runs task(i) for i in [0, n) on `threads` threads, each taking the next index; the first
/// exception is rethrown here after all threads have joined.
template <class Task>
void parallel_for(std::size_t n, int threads, const Task& task) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < thread_count(threads, n); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace airplane::study_detail
