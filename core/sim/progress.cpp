// progress.cpp — a single self-overwriting line on stderr.
#include "sim/progress.h"

#include <cstdio>

namespace swarmsim {

ProgressLine::ProgressLine(int64_t total, bool enabled)
    : total_(total), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressLine::redraw(int64_t done) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
  std::fprintf(stderr, "\r  iteration %lld/%lld (%3.0f%%)  %.0f it/s  ETA %.0f s   ",
               static_cast<long long>(done), static_cast<long long>(total_),
               100.0 * static_cast<double>(done) / static_cast<double>(total_), rate, eta);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::clear() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r%80s\r", "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace swarmsim
