// Native multithreading for the stages whose work splits into independent parts: each part
// writes its own outputs (or, level by level, parts that do not touch each other), so results
// are the same for any thread count. Without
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

// Calls body(thread, item) for every item of every level, level by level: the items of level l,
// [level_offsets[l], level_offsets[l + 1]), in `threads` contiguous ranges at once, and a level
// only once the one before has ended (its writes seen by the next). For a Gauss-Seidel sweep
// whose items of one level do not touch each other: the same result as one thread.
void parallel_levels(const std::vector<int64_t>& level_offsets, int threads,
                     const std::function<void(int thread, int64_t item)>& body);

}  // namespace hexcut
