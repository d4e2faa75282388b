#include "core/parallel.h"

#include <algorithm>
#include <exception>

#ifdef HEXCUT_THREADS
#include <thread>
#endif

namespace hexcut {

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
