#include "sim/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace swarmsim {
namespace {

// every item is visited exactly once, by chunks that tile [0, n), for many jobs in a row
void expectEveryItemOnce(int threads, int jobs) {
  ThreadPool pool(threads);
  EXPECT_EQ(pool.threads(), threads);
  for (int job = 0; job < jobs; ++job) {
    const int n = 1 + job % 150;
    std::vector<std::atomic<int>> visits(static_cast<size_t>(n));
    pool.parallelFor(n, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) visits[static_cast<size_t>(i)].fetch_add(1);
    });
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(visits[static_cast<size_t>(i)].load(), 1) << job << ":" << i;
  }
}

TEST(ThreadPool, OneThreadRunsTheWholeRangeInline) {
  expectEveryItemOnce(1, 50);
}

TEST(ThreadPool, TwoThreadsVisitEveryItemOnceOverManyJobs) {
  expectEveryItemOnce(2, 3000);
}

TEST(ThreadPool, MoreThreadsThanCoresStillVisitEveryItemOnce) {
  // (no spinning then: the workers sleep between jobs)
  expectEveryItemOnce(static_cast<int>(std::thread::hardware_concurrency()) + 2, 300);
}

TEST(ThreadPool, WorkersThatSleptWakeForTheNextJob) {
  // jobs far apart: the workers give up spinning and sleep, and must still be woken
  ThreadPool pool(2);
  for (int job = 0; job < 5; ++job) {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    std::atomic<int> sum{0};
    pool.parallelFor(100, [&](int begin, int end) {
      for (int i = begin; i < end; ++i) sum.fetch_add(i);
    });
    EXPECT_EQ(sum.load(), 4950);
  }
}

}  // namespace
}  // namespace swarmsim
