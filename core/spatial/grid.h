// grid.h — a uniform grid over circle centres: the overlaps of a large swarm's moves (over
// kPairwiseRobots) and the placement of robots. (Rays and tokens use RayGrid, neighbour queries
// Simulation's own cells.)
//
// Each item is binned by its centre only; a query for "circles of radius R touching a region"
// widens the region by R. Items can be inserted and removed one at a time (a robot going back
// to where it was) or the whole grid rebuilt (robots move every step). Within a cell items are kept
// in no particular order: every query that must be deterministic breaks ties by item index.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "spatial/cell_layout.h"

namespace swarmsim {

class UniformGrid {
 public:
  UniformGrid() = default;
  UniformGrid(float width, float height, float cellSize) { reset(width, height, cellSize); }

  void reset(float width, float height, float cellSize) {
    layout_ = CellLayout(width, height, cellSize);
    cells_.assign(static_cast<size_t>(layout_.cells()), {});
    where_.clear();
  }

  int nx() const { return layout_.nx; }
  int ny() const { return layout_.ny; }
  float cellSize() const { return layout_.size; }
  int cellX(float x) const { return layout_.cellX(x); }
  int cellY(float y) const { return layout_.cellY(y); }
  const std::vector<int32_t>& cell(int cx, int cy) const { return cells_[cy * layout_.nx + cx]; }

  void clear() {
    for (auto& c : cells_) c.clear();
    std::fill(where_.begin(), where_.end(), -1);
  }
  // puts item INDEX (centre x, y) into the grid; an item is in at most one cell
  void insert(int32_t index, float x, float y) {
    if (static_cast<size_t>(index) >= where_.size()) where_.resize(index + 1, -1);
    const int c = cellY(y) * layout_.nx + cellX(x);
    cells_[c].push_back(index);
    where_[index] = c;
  }
  void remove(int32_t index) {
    int& c = where_[index];
    auto& v = cells_[c];
    auto it = std::find(v.begin(), v.end(), index);
    *it = v.back();
    v.pop_back();
    c = -1;
  }
  // item INDEX's centre now (x, y): put in the grid or into another cell, unless it is in
  // the cell of (x, y) already
  void move(int32_t index, float x, float y) {
    if (contains(index)) {
      if (where_[index] == cellY(y) * layout_.nx + cellX(x)) return;
      remove(index);
    }
    insert(index, x, y);
  }
    bool contains(int32_t index) const {
    return static_cast<size_t>(index) < where_.size() && where_[index] >= 0;
  }
  // rebuilds from scratch with items 0..count-1 (emptying only the cells in use)
  void rebuild(const float* x, const float* y, int count) {
    for (int& c : where_) {
      if (c >= 0) cells_[c].clear();
      c = -1;
    }
    for (int i = 0; i < count; ++i) insert(i, x[i], y[i]);
  }
  // calls f(index) for every item whose cell intersects the square [x-r, x+r] x [y-r, y+r]
  // (a superset of the items within distance r; the caller tests the distance)
  template <class F>
  void forEachCandidate(float x, float y, float r, F&& f) const {
    const int x0 = cellX(x - r), x1 = cellX(x + r);
    const int y0 = cellY(y - r), y1 = cellY(y + r);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (int32_t i : cells_[cy * layout_.nx + cx]) f(i);
  }

 private:
  CellLayout layout_;
  std::vector<std::vector<int32_t>> cells_;
  std::vector<int> where_;
};

}  // namespace swarmsim
