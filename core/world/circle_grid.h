// circle_grid.h — a uniform grid of equal discs, each stored in every cell its bounding box
// overlaps, for ray casting.
//
// Because a disc sits in every cell it can touch, a ray only needs the cells it passes
// through (a 2D DDA), and the first cell in which a hit lies no further than the cell's exit
// ends the search. Entries keep the disc centre beside its id, so a cell is one contiguous
// read. Discs are inserted and removed one at a time (tokens) or all moved at once (robots).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace swarmsim {

class CircleGrid {
 public:
  // a disc in a cell: centre and id (12 bytes)
  struct Entry {
    float x, y;
    int32_t id;
  };

  CircleGrid() = default;
  CircleGrid(float width, float height, float cellSize, float radius) {
    reset(width, height, cellSize, radius);
  }

  void reset(float width, float height, float cellSize, float radius) {
    cell_ = cellSize;
    inv_ = 1.0f / cellSize;
    radius_ = radius;
    nx_ = std::max(1, static_cast<int>(std::ceil(width / cellSize)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height / cellSize)));
    cells_.assign(static_cast<size_t>(nx_) * ny_, {});
    x_.clear();
    y_.clear();
    in_.clear();
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  float cellSize() const { return cell_; }
  float radius() const { return radius_; }
  int cellX(float x) const { return std::clamp(static_cast<int>(x * inv_), 0, nx_ - 1); }
  int cellY(float y) const { return std::clamp(static_cast<int>(y * inv_), 0, ny_ - 1); }
  const std::vector<Entry>& cell(int cx, int cy) const { return cells_[cy * nx_ + cx]; }
  bool contains(int32_t id) const { return static_cast<size_t>(id) < in_.size() && in_[id]; }

  // disc ID centred at (x, y) goes into every cell its bounding box overlaps
  void insert(int32_t id, float x, float y) {
    if (static_cast<size_t>(id) >= in_.size()) {
      x_.resize(id + 1);
      y_.resize(id + 1);
      in_.resize(id + 1, 0);
    }
    x_[id] = x;
    y_[id] = y;
    in_[id] = 1;
    forCells(x, y, [&](std::vector<Entry>& c) { c.push_back({x, y, id}); });
  }
  void remove(int32_t id) {
    forCells(x_[id], y_[id], [&](std::vector<Entry>& c) {
      auto it = std::find_if(c.begin(), c.end(), [id](const Entry& e) { return e.id == id; });
      *it = c.back();
      c.pop_back();
    });
    in_[id] = 0;
  }
  void clear() {
    for (auto& c : cells_) c.clear();
    std::fill(in_.begin(), in_.end(), 0);
  }
  // discs 0..count-1 at new centres (only the cells they leave and enter are touched)
  void moveAll(const float* x, const float* y, int count) {
    for (int32_t i = 0; i < count; ++i) {
      if (contains(i)) {
        if (x_[i] == x[i] && y_[i] == y[i]) continue;
        remove(i);
      }
      insert(i, x[i], y[i]);
    }
  }
  // calls f(id) for the discs in the cells touching [x-r, x+r] x [y-r, y+r]; a disc may come
  // more than once
  template <class F>
  void forEachCandidate(float x, float y, float r, F&& f) const {
    for (int cy = cellY(y - r); cy <= cellY(y + r); ++cy)
      for (int cx = cellX(x - r); cx <= cellX(x + r); ++cx)
        for (const Entry& e : cells_[cy * nx_ + cx]) f(e.id);
  }

 private:
  template <class F>
  void forCells(float x, float y, F&& f) {
    const int x0 = cellX(x - radius_), x1 = cellX(x + radius_);
    const int y0 = cellY(y - radius_), y1 = cellY(y + radius_);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) f(cells_[cy * nx_ + cx]);
  }

  float cell_ = 1, inv_ = 1, radius_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<Entry>> cells_;
  std::vector<float> x_, y_;  // where each disc was inserted
  std::vector<uint8_t> in_;
};

}  // namespace swarmsim
