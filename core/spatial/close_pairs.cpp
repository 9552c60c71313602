// close_pairs.cpp — the Verlet list of a small swarm's move phase.
#include "spatial/close_pairs.h"

#include <algorithm>

#include "spatial/cell_layout.h"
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
  if (n > kPairwiseRobots) {
    makeFromCells(x, y, n);
    return;
  }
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

void ClosePairs::makeFromCells(const float* x, const float* y, int n) {
  // the robots binned by a counting sort into cells as wide as the listed distance, over the
  // box of their positions (robots ascending within a cell)
  const float listed = reach_ + 2.0f * skin_ + 1.0f, listed2 = listed * listed;
  float right = 0, bottom = 0;
  for (int i = 0; i < n; ++i) {
    right = std::max(right, x[i]);
    bottom = std::max(bottom, y[i]);
  }
  const CellLayout cells(right + 1.0f, bottom + 1.0f, listed);
  cellStart_.assign(static_cast<size_t>(cells.cells()) + 1, 0);
  cellOf_.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int c = cells.cellY(y[i]) * cells.nx + cells.cellX(x[i]);
    cellOf_[static_cast<size_t>(i)] = c;
    ++cellStart_[static_cast<size_t>(c) + 1];
  }
  for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  binned_.resize(static_cast<size_t>(n));
  {
    std::vector<int32_t>& next = cellNext_;
    next.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < n; ++i) binned_[static_cast<size_t>(next[cellOf_[i]]++)] = i;
  }
  // each robot's partners: the robots of the cells its square (1 px wider) touches within the
  // listed distance, as robotsWithinAll tests them (dx = x[j] - x[i]), sorted ascending
  pairs_.clear();
  partners_.clear();
  start_.assign(static_cast<size_t>(n) + 1, 0);
  const float wide = listed + 1.0f;
  for (int i = 0; i < n; ++i) {
    start_[static_cast<size_t>(i)] = static_cast<int32_t>(partners_.size());
    const float px = x[i], py = y[i];
    const int x0 = cells.cellX(px - wide), x1 = cells.cellX(px + wide);
    const int y0 = cells.cellY(py - wide), y1 = cells.cellY(py + wide);
    for (int cy = y0; cy <= y1; ++cy) {
      const int32_t* b = binned_.data() + cellStart_[static_cast<size_t>(cy * cells.nx + x0)];
      const int32_t* last = binned_.data() + cellStart_[static_cast<size_t>(cy * cells.nx + x1 + 1)];
      for (; b != last; ++b) {
        const int32_t j = *b;
        const float dx = x[j] - px, dy = y[j] - py;
        if (j != i && dx * dx + dy * dy <= listed2) partners_.push_back(j);
      }
    }
    const auto first = partners_.begin() + start_[static_cast<size_t>(i)];
    std::sort(first, partners_.end());
    for (auto j = first; j != partners_.end(); ++j) {
      if (*j > i) pairs_.push_back({i, *j});
    }
  }
  start_[static_cast<size_t>(n)] = static_cast<int32_t>(partners_.size());
}

}  // namespace swarmsim
