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

  // the threads a job runs on now: all of them, or the caller alone while serial
  int threads() const { return serial_ ? 1 : size(); }
  // the threads the pool holds (the caller and its workers)
  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // from now on every job on the caller alone (SERIAL), or on all threads again; only between
  // jobs (not while one is launched)
  void setSerial(bool serial);
  void parallelFor(int n, const std::function<void(int, int)>& f);
  // work beside the caller's: F(k) for every k < CHUNKS, the chunks taken one by one from a
  // counter by the workers from now on, and by the caller in join(), which returns once every
  // chunk is done. Results are independent of who takes which chunk as long as F(k) writes
  // only chunk k's items. One job at a time (no parallelFor in between); F must outlive join()
  void launch(int chunks, const std::function<void(int)>& f);
  void join();
  bool launched() const { return launched_; }

 private:
  void workerLoop(int index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int jobSize_ = 0;
  const std::function<void(int)>* chunkJob_ = nullptr;  // launch's (job_ is then nullptr)
  std::atomic<int> nextChunk_{0};
  bool launched_ = false;
  // the chunks of the launched job left, taken until none is
  void takeChunks();
  std::atomic<long> generation_{0};  // a new job when it changes (set under the mutex)
  std::atomic<int> pending_{0};      // workers still on the job
  std::atomic<bool> stop_{false};
  bool serial_ = false;
  std::chrono::microseconds spin_;  // how long to spin before sleeping
};

}  // namespace swarmsim
