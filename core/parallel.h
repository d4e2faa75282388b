// Native multithreading for the stages whose work splits into independent parts: each part
// writes its own outputs, so results are the same for any thread count. Without
// HEXCUT_THREADS (the WebAssembly build, which has no pthreads) everything runs on the
// calling thread.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace hexcut {

// More threads than this are refused (cut options, the CLI): a typo, not a machine.
inline constexpr int kMaxThreads = 256;

// What a thread-count option of 0 stands for: one thread per hardware thread (1 without
// threads).
int hardware_threads();

// Calls body(begin, end) on `threads` contiguous ranges that cover [0, count), each on a thread
// of its own (the calling thread takes the first). An exception in a range is rethrown here
// once every range has ended.
void parallel_ranges(int64_t count, int threads,
                     const std::function<void(int64_t begin, int64_t end)>& body);

// Runs the tasks, at most `threads` at a time (tasks[i] on thread i % threads, in order).
void parallel_tasks(int threads, const std::vector<std::function<void()>>& tasks);

}  // namespace hexcut
