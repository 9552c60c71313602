// close_pairs.cpp — the Verlet list of a small swarm's move phase.
#include "spatial/close_pairs.h"

#include "spatial/robot_proximity.h"

namespace swarmsim {

bool ClosePairs::update(const float* x, const float* y, const float* oldX, const float* oldY,
                        int n) {
  // every robot still within the skin of its anchor, where it was and where it would go
  // (one flag for all: a branch per robot would be a coin flip)
  bool kept = anchorX_.size() == static_cast<size_t>(n);
  if (kept) {
    const float skin2 = skin_ * skin_;
    int strayed = 0;
    for (int i = 0; i < n; ++i) {
      const float ax = anchorX_[i], ay = anchorY_[i];
      const float dx = x[i] - ax, dy = y[i] - ay;
      const float ox = oldX[i] - ax, oy = oldY[i] - ay;
      strayed |=
          static_cast<int>(dx * dx + dy * dy > skin2) | static_cast<int>(ox * ox + oy * oy > skin2);
    }
    kept = strayed == 0;
  }
  if (kept) return false;
  make(x, y, n);
  return true;
}

void ClosePairs::make(const float* x, const float* y, int n) {
  anchorX_.assign(x, x + n);
  anchorY_.assign(y, y + n);
  // every pair within reach + 2 skin + 1 px, as rows of bits, read out in ascending order
  const int words = (n + 63) / 64;
  rows_.resize(static_cast<size_t>(n) * static_cast<size_t>(words));
  const float listed = reach_ + 2.0f * skin_ + 1.0f;
  robotsWithinAll(x, y, n, listed * listed, words, rows_.data());
  pairs_.clear();
  partners_.clear();
  start_.assign(static_cast<size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    start_[static_cast<size_t>(i)] = static_cast<int32_t>(partners_.size());
    forEachRobotIn(rows_.data() + static_cast<size_t>(i) * static_cast<size_t>(words), words,
                   [&](int32_t j) {
                     partners_.push_back(j);
                     if (j > i) pairs_.push_back({i, j});
                   });
  }
  start_[static_cast<size_t>(n)] = static_cast<int32_t>(partners_.size());
}

}  // namespace swarmsim
