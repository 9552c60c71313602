// thread_use.h — whether a run on threads steps on all of them or on the calling thread alone.
//
// On some machines a run on two threads is slower than on one: on this VM the two processors
// are at times a long way apart (a cache line 160-230 ns from one to the other), and every
// line one writes and the other reads then costs more than the second thread's work saves
// (wander at 400 robots: 0.87x one thread). Every phase gives the same bits at any thread
// count, so which way a step runs is speed's alone, and it is chosen from the steps' own
// times: each cycle ends with two trials, TRIAL steps the way that holds, then TRIAL steps
// the other way, and the way whose fastest step (less the first SKIP steps of each trial,
// while its caches fill) was faster by MARGIN holds the next cycle. The first cycle is the two
// trials alone, so that a short run is not held the slow way for a whole period.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace swarmsim {

struct ThreadTrials {
  int period = 1000;     // steps from the end of one cycle to the end of the next
  int trial = 24;        // steps of each way compared at a cycle's end
  int skip = 4;          // each trial's first steps, not compared
  double margin = 0.03;  // the other way takes over when its fastest step is this much faster
};

class ThreadUseChooser {
 public:
  explicit ThreadUseChooser(ThreadTrials trials = {}) : t_(trials) {
    if (t_.trial < 1 || t_.skip < 0 || t_.skip >= t_.trial || t_.period < 2 * t_.trial ||
        !(t_.margin >= 0 && t_.margin < 1)) {
      throw std::invalid_argument("ThreadTrials: need 0 <= skip < trial, period >= 2 trial");
    }
  }

  // whether the next step runs on all threads
  bool allThreads() const { return inOtherTrial() ? !holdAll_ : holdAll_; }
  // the step just run (the way allThreads() said) took NS nanoseconds
  void stepped(double ns) {
    const int length = cycleLength();
    const int heldTrial = length - 2 * t_.trial;  // where the holding way's trial starts
    if (at_ >= heldTrial + t_.skip && at_ < length - t_.trial) held_ = std::min(held_, ns);
    if (at_ >= length - t_.trial + t_.skip) other_ = std::min(other_, ns);
    if (++at_ < length) return;
    // the cycle's end: the faster way holds the next one
    if (other_ < held_ * (1 - t_.margin)) holdAll_ = !holdAll_;
    held_ = other_ = std::numeric_limits<double>::infinity();
    at_ = 0;
    first_ = false;
  }

 private:
  int cycleLength() const { return first_ ? 2 * t_.trial : t_.period; }
  bool inOtherTrial() const { return at_ >= cycleLength() - t_.trial; }

  ThreadTrials t_;
  bool holdAll_ = true;  // the threads asked for, until a trial finds one faster
  bool first_ = true;
  int at_ = 0;  // steps into the cycle
  double held_ = std::numeric_limits<double>::infinity();
  double other_ = std::numeric_limits<double>::infinity();
};

}  // namespace swarmsim
