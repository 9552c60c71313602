// thread_use_test.cpp — which way each step runs, from the steps' times (thread_use.h), worked
// by hand, and a run that switches between its threads and one the same as on one thread.
#include "sim/thread_use.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace swarmsim {
namespace {

// the ways the chooser gives over a run whose steps take ALL ns on all threads and ONE ns on
// one ("A" all, "1" one), as a string, one letter a step
std::string ways(ThreadTrials trials, int steps, double all, double one) {
  ThreadUseChooser chooser(trials);
  std::string out;
  for (int i = 0; i < steps; ++i) {
    const bool a = chooser.allThreads();
    out += a ? 'A' : '1';
    chooser.stepped(a ? all : one);
  }
  return out;
}

TEST(ThreadUse, TheFasterWayHoldsEachCycle) {
  // period 10, trials of 2, none skipped, a margin of 3%: the first cycle is the two trials
  // alone (AA, then 11); each later cycle is 8 steps the holding way (its last 2 its trial)
  // and 2 the other way
  const ThreadTrials t{10, 2, 0, 0.03};
  struct Case {
    double all, one;  // ns a step on all threads, on one
    int steps;
    const char* ways;
    const char* why;
  };
  const Case cases[] = {
      {100, 90, 24, "AA1111111111AA11111111AA", "90 beats 100 by more than 3%: one holds"},
      {60, 100, 24, "AA11AAAAAAAA11AAAAAAAA11", "all threads faster: they hold"},
      {100, 98, 14, "AA11AAAAAAAA11", "98 is only 2% below 100: all threads stay"},
  };
  for (const Case& c : cases) EXPECT_EQ(ways(t, c.steps, c.all, c.one), c.ways) << c.why;
}

TEST(ThreadUse, TheFastestComparedStepDecides) {
  // period 8, trials of 3 skipping 1: first cycle A A A 1 1 1, compared: steps 1-2 (all:
  // 100, 70) and 4-5 (one: 80, 75); the fastest, 70 against 75: all threads hold. Each
  // trial's first step (10 ns, faster than any) is skipped
  ThreadUseChooser chooser({8, 3, 1, 0.03});
  const std::vector<double> times = {10, 100, 70, 10, 80, 75};
  std::string out;
  for (const double ns : times) {
    out += chooser.allThreads() ? 'A' : '1';
    chooser.stepped(ns);
  }
  EXPECT_EQ(out, "AAA111");
  EXPECT_TRUE(chooser.allThreads());  // (held: the next cycle starts on all threads)
  // the next cycle: 2 held steps, then trials at 2-4 (all) and 5-7 (one), 1 skipped each;
  // all 90 and 95, one 60: one takes over
  const std::vector<double> next = {90, 90, 1, 90, 95, 1, 60, 62};
  out.clear();
  for (const double ns : next) {
    out += chooser.allThreads() ? 'A' : '1';
    chooser.stepped(ns);
  }
  EXPECT_EQ(out, "AAAAA111");
  EXPECT_FALSE(chooser.allThreads());
}

TEST(ThreadUse, BadTrialsAreRefused) {
  EXPECT_THROW(ThreadUseChooser({10, 2, 2, 0.03}), std::invalid_argument);  // skip = trial
  EXPECT_THROW(ThreadUseChooser({3, 2, 0, 0.03}), std::invalid_argument);   // period < 2 trial
  EXPECT_THROW(ThreadUseChooser({10, 0, 0, 0.03}), std::invalid_argument);
  EXPECT_THROW(ThreadUseChooser({10, 2, 0, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim
