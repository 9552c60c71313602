// cell_order.h — points in the order of the cells that hold them, cells in strips: an order in
// which points near each other come near each other, so that work done point by point (a
// robot's rays) finds in the cache what the points before it brought there.
//
// The cells of a CellLayout are taken in strips of kStripRows rows, each strip column by
// column, each column of a strip top to bottom; the points of one cell in ascending index. A
// counting sort: one pass to count, one over the cells, one to place.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "spatial/cell_layout.h"

namespace swarmsim {

class CellOrder {
 public:
  // rows per strip: a ray of a few cells from a robot in the strip stays within the strip and
  // its neighbours, whose cells the robots beside it in the order walk too
  static constexpr int kStripRows = 4;

  CellOrder() = default;
  explicit CellOrder(const CellLayout& cells) { reset(cells); }
  void reset(const CellLayout& cells) {
    cells_ = cells;
    strips_ = (cells.ny + kStripRows - 1) / kStripRows;
    starts_.assign(static_cast<size_t>(strips_) * kStripRows * static_cast<size_t>(cells.nx) + 1,
                   0);
  }

  // the rank of the cell holding (X, Y) in the order (cells outside the layout: its edge's)
  int rankOf(float x, float y) const {
    const int cx = cells_.cellX(x), cy = cells_.cellY(y);
    return (cy / kStripRows) * (kStripRows * cells_.nx) + cx * kStripRows + cy % kStripRows;
  }

  // points 0..N-1 at (X[i], Y[i]) into ORDER (room for N), by the rank of their cells, ties in
  // ascending index
  void sort(const float* x, const float* y, int n, int32_t* order) {
    if (ranks_.size() < static_cast<size_t>(n)) ranks_.resize(static_cast<size_t>(n));
    std::fill(starts_.begin(), starts_.end(), 0);
    for (int i = 0; i < n; ++i) {
      const int rank = rankOf(x[i], y[i]);
      ranks_[static_cast<size_t>(i)] = rank;
      ++starts_[static_cast<size_t>(rank) + 1];
    }
    // (each cell's first place, then moved on as its points are placed)
    for (size_t c = 1; c < starts_.size(); ++c) starts_[c] += starts_[c - 1];
    for (int i = 0; i < n; ++i) {
      order[starts_[static_cast<size_t>(ranks_[static_cast<size_t>(i)])]++] = i;
    }
  }

 private:
  CellLayout cells_;
  int strips_ = 0;
  std::vector<int32_t> starts_;  // per rank + 1: counts, then first places
  std::vector<int32_t> ranks_;   // per point: its cell's rank
};

}  // namespace swarmsim
