// The time of each stage of a cut, as the cut goes: end(stage) closes the stage running since
// the previous end.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "core/cut.h"

namespace hexcut {

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& timings) : timings_(timings) {}
  // A stage run again (the kept part meshed a second way) adds to its time.
  void end(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    for (StageTiming& t : timings_)
      if (t.stage == stage) {
        t.seconds += seconds;
        return;
      }
    timings_.push_back({stage, seconds});
  }

 private:
  std::vector<StageTiming>& timings_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace hexcut
