// parallel.cpp — the worker pool behind parallelFor.
#include "sim/parallel.h"

#include <chrono>
#include <stdexcept>

#include "simd/simd.h"

namespace swarmsim {

namespace {

// how long a thread spins on a condition before it sleeps on the condition variable (when
// every thread has a core of its own; with fewer cores than threads, spinning only takes
// time from the threads with work, so nobody spins)
constexpr auto kSpin = std::chrono::microseconds(200);

// true as soon as DONE() holds, false when SPIN passed first
template <class Done>
bool spinUntil(std::chrono::microseconds spin, Done&& done) {
  if (spin.count() == 0) return done();
  const auto until = std::chrono::steady_clock::now() + spin;
  for (int round = 0;; ++round) {
    if (done()) return true;
    simd::cpuRelax();
    if (round % 64 == 63 && std::chrono::steady_clock::now() > until) return done();
  }
}

// the chunk [begin, end) of N items given to worker K of T
std::pair<int, int> chunk(int n, int k, int t) {
  const long begin = static_cast<long>(n) * k / t;
  const long end = static_cast<long>(n) * (k + 1) / t;
  return {static_cast<int>(begin), static_cast<int>(end)};
}

}  // namespace

ThreadPool::ThreadPool(int threads)
    : spin_(static_cast<unsigned>(threads) <= std::thread::hardware_concurrency()
                ? kSpin
                : std::chrono::microseconds(0)) {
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

void ThreadPool::setSerial(bool serial) {
  if (launched_) throw std::logic_error("ThreadPool::setSerial while a job is launched");
  serial_ = serial;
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
    chunkJob_ = nullptr;
    jobSize_ = n;
    pending_.store(t - 1);
    generation_.fetch_add(1);
  }
  start_.notify_all();
  const auto [b, e] = chunk(n, 0, t);
  f(b, e);
  const auto finished = [this] { return pending_.load() == 0; };
  if (!spinUntil(spin_, finished)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, finished);
  }
}

void ThreadPool::launch(int chunks, const std::function<void(int)>& f) {
  launched_ = true;
  if (threads() == 1) {
    // (no worker: the caller takes every chunk in join)
    chunkJob_ = &f;
    jobSize_ = chunks;
    nextChunk_.store(0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = nullptr;
    chunkJob_ = &f;
    jobSize_ = chunks;
    nextChunk_.store(0);
    pending_.store(threads() - 1);
    generation_.fetch_add(1);
  }
  start_.notify_all();
}

void ThreadPool::takeChunks() {
  for (int k = nextChunk_.fetch_add(1); k < jobSize_; k = nextChunk_.fetch_add(1)) (*chunkJob_)(k);
}

void ThreadPool::join() {
  if (!launched_) return;
  launched_ = false;
  takeChunks();
  if (threads() == 1) return;
  const auto finished = [this] { return pending_.load() == 0; };
  if (!spinUntil(spin_, finished)) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, finished);
  }
}

void ThreadPool::workerLoop(int index) {
  long seen = 0;
  const auto news = [&] { return stop_.load() || generation_.load() != seen; };
  for (;;) {
    // the next job: spin a little, then sleep (a worker that sleeps checks under the mutex
    // the job is published under, so it cannot miss the notification)
    if (!spinUntil(spin_, news)) {
      std::unique_lock lock(mutex_);
      start_.wait(lock, news);
    }
    if (stop_.load()) return;
    seen = generation_.load();
    if (job_ != nullptr) {
      const auto [b, e] = chunk(jobSize_, index, size());
      (*job_)(b, e);
    } else {
      takeChunks();
    }
    // the last worker done wakes the caller if it sleeps (under the mutex, as above)
    if (pending_.fetch_sub(1) == 1) {
      std::lock_guard lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace swarmsim
