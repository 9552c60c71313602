// parallel.h — a fixed pool of worker threads for the per-robot phases.
//
// parallelFor(n, f) splits [0, n) into one contiguous chunk per thread and calls f(begin, end)
// on each; it returns when all are done. With one thread it just calls f(0, n). Results are
// independent of the thread count as long as f(begin, end) writes only items in its range.
#pragma once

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
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace swarmsim
