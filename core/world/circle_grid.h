// circle_grid.h — a uniform grid of equal discs, each stored in every cell its bounding box
// overlaps, for ray casting.
//
// Because a disc sits in every cell it can touch, a ray only needs the cells it passes
// through (a 2D DDA), and the first cell in which a hit lies no further than the cell's exit
// ends the search. Entries keep the disc centre beside its id, and all cells live in one flat
// array with the same capacity each (grown for all cells when one overflows), so a cell is
// one contiguous read with no pointer to follow. Discs are inserted and removed one at a time
// (tokens) or all moved at once (robots).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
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
    capacity_ = kInitialCapacity;
    count_.assign(static_cast<size_t>(nx_) * ny_, 0);
    entries_.assign(count_.size() * capacity_, Entry{});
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
  std::span<const Entry> cell(int cx, int cy) const { return cellAt(cy * nx_ + cx); }
  // the same by linear index cy * nx() + cx
  std::span<const Entry> cellAt(int c) const {
    return {entries_.data() + static_cast<size_t>(c) * capacity_, count_[c]};
  }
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
    forCells(x, y, [&](int c) {
      if (count_[c] == capacity_) grow();
      entries_[static_cast<size_t>(c) * capacity_ + count_[c]++] = Entry{x, y, id};
    });
  }
  void remove(int32_t id) {
    forCells(x_[id], y_[id], [&](int c) {
      Entry* first = entries_.data() + static_cast<size_t>(c) * capacity_;
      Entry* last = first + count_[c] - 1;
      Entry* it = std::find_if(first, last, [id](const Entry& e) { return e.id == id; });
      *it = *last;
      --count_[c];
    });
    in_[id] = 0;
  }
  void clear() {
    std::fill(count_.begin(), count_.end(), 0);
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
    forEachEntry(x, y, r, [&](const Entry& e) { f(e.id); });
  }
  // the same with the whole entry (centre beside the id)
  template <class F>
  void forEachEntry(float x, float y, float r, F&& f) const {
    for (int cy = cellY(y - r); cy <= cellY(y + r); ++cy)
      for (int cx = cellX(x - r); cx <= cellX(x + r); ++cx)
        for (const Entry& e : cell(cx, cy)) f(e);
  }

 private:
  static constexpr uint32_t kInitialCapacity = 8;

  template <class F>
  void forCells(float x, float y, F&& f) {
    const int x0 = cellX(x - radius_), x1 = cellX(x + radius_);
    const int y0 = cellY(y - radius_), y1 = cellY(y + radius_);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) f(cy * nx_ + cx);
  }
  // every cell gets twice the room (rare: only when one cell overflows)
  void grow() {
    const uint32_t wider = 2 * capacity_;
    std::vector<Entry> moved(count_.size() * wider);
    for (size_t c = 0; c < count_.size(); ++c) {
      std::copy_n(entries_.data() + c * capacity_, count_[c], moved.data() + c * wider);
    }
    entries_.swap(moved);
    capacity_ = wider;
  }

  float cell_ = 1, inv_ = 1, radius_ = 0;
  int nx_ = 1, ny_ = 1;
  uint32_t capacity_ = kInitialCapacity;  // entries per cell, the same for all
  std::vector<uint32_t> count_;           // entries in each cell
  std::vector<Entry> entries_;            // cell c at [c * capacity_, c * capacity_ + count_[c])
  std::vector<float> x_, y_;              // where each disc was inserted
  std::vector<uint8_t> in_;
};

}  // namespace swarmsim
