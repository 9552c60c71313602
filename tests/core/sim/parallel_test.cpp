#include "sim/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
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

// a launched job: every chunk taken exactly once, by the workers while the caller is busy
// elsewhere and by the caller in join(), for job after job (a parallelFor between them)
void expectEveryChunkOnce(int threads, int jobs) {
  ThreadPool pool(threads);
  for (int job = 0; job < jobs; ++job) {
    const int chunks = job % 40;
    std::vector<std::atomic<int>> visits(static_cast<size_t>(chunks));
    const std::function<void(int)> f = [&](int k) { visits[static_cast<size_t>(k)].fetch_add(1); };
    pool.launch(chunks, f);
    EXPECT_TRUE(pool.launched());
    if (job % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(50));
    pool.join();
    EXPECT_FALSE(pool.launched());
    for (int k = 0; k < chunks; ++k)
      ASSERT_EQ(visits[static_cast<size_t>(k)].load(), 1) << job << ":" << k;
    if (job % 5 == 0) {
      std::atomic<int> sum{0};
      pool.parallelFor(10, [&](int begin, int end) {
        for (int i = begin; i < end; ++i) sum.fetch_add(i);
      });
      ASSERT_EQ(sum.load(), 45);
    }
  }
}

TEST(ThreadPool, LaunchedChunksAreEachTakenOnce) {
  expectEveryChunkOnce(1, 50);
  expectEveryChunkOnce(2, 2000);
  expectEveryChunkOnce(static_cast<int>(std::thread::hardware_concurrency()) + 2, 200);
}

TEST(ThreadPool, TheWorkersTakeChunksBeforeTheCallerJoins) {
  // (the caller's work beside the job: here it waits until some worker took a chunk)
  ThreadPool pool(2);
  std::atomic<int> taken{0};
  const std::function<void(int)> f = [&](int) { taken.fetch_add(1); };
  pool.launch(8, f);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (taken.load() == 0 && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  EXPECT_GT(taken.load(), 0);
  pool.join();
  EXPECT_EQ(taken.load(), 8);
  pool.join();  // (nothing launched: returns at once)
}

TEST(ThreadPool, SerialRunsEveryJobOnTheCaller) {
  // (while serial, a job's chunks all run on the calling thread; then on all threads again)
  ThreadPool pool(2);
  EXPECT_EQ(pool.size(), 2);
  pool.setSerial(true);
  EXPECT_EQ(pool.threads(), 1);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0}, calls{0};
  pool.parallelFor(100, [&](int begin, int end) {
    calls.fetch_add(1);
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, 100);
    if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
  });
  const std::function<void(int)> chunkJob = [&](int) {
    if (std::this_thread::get_id() != caller) elsewhere.fetch_add(1);
  };
  pool.launch(8, chunkJob);
  EXPECT_THROW(pool.setSerial(false), std::logic_error);  // (not while a job is launched)
  pool.join();
  EXPECT_EQ(calls.load(), 1);
  EXPECT_EQ(elsewhere.load(), 0);
  pool.setSerial(false);
  EXPECT_EQ(pool.threads(), 2);
  std::atomic<int> chunks{0};
  pool.parallelFor(100, [&](int, int) { chunks.fetch_add(1); });
  EXPECT_EQ(chunks.load(), 2);
}

}  // namespace
}  // namespace swarmsim
