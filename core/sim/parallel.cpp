// parallel.cpp — the worker pool behind parallelFor.
#include "sim/parallel.h"

namespace swarmsim {

namespace {

// the chunk [begin, end) of N items given to worker K of T
std::pair<int, int> chunk(int n, int k, int t) {
  const long begin = static_cast<long>(n) * k / t;
  const long end = static_cast<long>(n) * (k + 1) / t;
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::parallelFor(int n, const std::function<void(int, int)>& f) {
  const int t = threads();
  if (t == 1 || n < 2) {
    f(0, n);
    return;
  }
  // hand the job to the workers, do chunk 0 here, then wait for the rest
  {
    std::lock_guard lock(mutex_);
    job_ = &f;
    jobSize_ = n;
    pending_ = t - 1;
    ++generation_;
  }
  start_.notify_all();
  const auto [b, e] = chunk(n, 0, t);
  f(b, e);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void ThreadPool::workerLoop(int index) {
  long seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job;
    int n;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = jobSize_;
    }
    const auto [b, e] = chunk(n, index, threads());
    (*job)(b, e);
    {
      std::lock_guard lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

}  // namespace swarmsim
