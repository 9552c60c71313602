// progress.h — the progress line of a long run on a terminal (iteration, iterations/s, ETA).
#pragma once

#include <chrono>
#include <cstdint>

namespace swarmsim {

class ProgressLine {
 public:
  ProgressLine(int64_t total, bool enabled);
  // cheap when called every iteration: redraws at most twice a second
  void update(int64_t done) {
    if (enabled_ && (done & 255) == 0) redraw(done);
  }
  void clear();

 private:
  void redraw(int64_t done);
  int64_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace swarmsim
