#include "core/parallel.h"

#include <algorithm>
#include <exception>

#ifdef HEXCUT_THREADS
#include <atomic>
#include <thread>
#endif

namespace hexcut {
#ifdef HEXCUT_THREADS
namespace {

// Threads wait here for each other between levels. Spinning, then yielding: a level of a
// sweep takes tens of microseconds, less than a sleeping thread takes to wake.
class LevelBarrier {
 public:
  explicit LevelBarrier(int threads) : threads_(threads) {}

  void arrive_and_wait() {
    const int64_t generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == threads_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      return;
    }
    for (int spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins)
      if (spins > 1000) std::this_thread::yield();
  }

 private:
  const int threads_;
  std::atomic<int> arrived_{0};
  std::atomic<int64_t> generation_{0};
};

}  // namespace
#endif

int hardware_threads() {
#ifdef HEXCUT_THREADS
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
#else
  return 1;
#endif
}

void parallel_tasks(int threads, const std::vector<std::function<void()>>& tasks) {
  const int n = static_cast<int>(tasks.size());
#ifdef HEXCUT_THREADS
  threads = std::min(threads, n);
  if (threads > 1) {
    std::vector<std::exception_ptr> errors(threads);
    auto run = [&](int t) {
      try {
        for (int i = t; i < n; i += threads) tasks[i]();
      } catch (...) {
        errors[t] = std::current_exception();
      }
    };
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(run, t);
    run(0);
    for (std::thread& w : workers) w.join();
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    return;
  }
#endif
  (void)threads;
  for (int i = 0; i < n; ++i) tasks[i]();
}

void parallel_levels(const std::vector<int64_t>& level_offsets, int threads,
                     const std::function<void(int thread, int64_t item)>& body) {
  const size_t levels = level_offsets.empty() ? 0 : level_offsets.size() - 1;
#ifdef HEXCUT_THREADS
  if (threads > 1) {
    LevelBarrier barrier(threads);
    std::vector<std::exception_ptr> errors(threads);
    std::vector<std::function<void()>> tasks;
    for (int t = 0; t < threads; ++t)
      tasks.push_back([&, t] {
        for (size_t l = 0; l < levels; ++l) {
          const int64_t first = level_offsets[l], size = level_offsets[l + 1] - first;
          if (size == 0) continue;  // every thread skips it
          // After an exception the thread still meets the others at every level.
          if (!errors[t]) try {
              for (int64_t i = first + size * t / threads; i < first + size * (t + 1) / threads;
                   ++i)
                body(t, i);
            } catch (...) {
              errors[t] = std::current_exception();
            }
          barrier.arrive_and_wait();
        }
      });
    parallel_tasks(threads, tasks);
    for (const std::exception_ptr& e : errors)
      if (e) std::rethrow_exception(e);
    return;
  }
#endif
  (void)threads;
  for (size_t l = 0; l < levels; ++l)
    for (int64_t i = level_offsets[l]; i < level_offsets[l + 1]; ++i) body(0, i);
}

void parallel_ranges(int64_t count, int threads,
                     const std::function<void(int64_t begin, int64_t end)>& body) {
  const int64_t parts = std::max<int64_t>(1, std::min<int64_t>(threads, count));
  std::vector<std::function<void()>> tasks;
  for (int64_t p = 0; p < parts; ++p) {
    const int64_t begin = count * p / parts, end = count * (p + 1) / parts;
    tasks.push_back([&body, begin, end] { body(begin, end); });
  }
  parallel_tasks(static_cast<int>(parts), tasks);
}

}  // namespace hexcut
