// parallel.h — a fixed pool of worker threads for the per-robot phases.
//
// parallelFor(n, f) splits [0, n) into one contiguous chunk per thread and calls f(begin, end)
// on each; it returns when all are done. With one thread it just calls f(0, n). Results are
// independent of the thread count as long as f(begin, end) writes only items in its range.
// A step's parallel phase takes tens of microseconds, about what waking a sleeping thread
// costs, so the workers and the caller spin for a short while before they sleep (only when
// the machine has a core for every thread).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmsim {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  void parallelFor(int n, const std::function<void(int, int)>& f);

 private:
  void workerLoop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int jobSize_ = 0;
  std::atomic<long> generation_{0};  // a new job when it changes (set under the mutex)
  std::atomic<int> pending_{0};      // workers still on the job
  std::atomic<bool> stop_{false};
  std::chrono::microseconds spin_;  // how long to spin before sleeping
};

}  // namespace swarmsim
