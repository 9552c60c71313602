// ray_grid.h — robots and tokens by cell, laid out for the ray caster's 4-wide disc tests.
//
// Like CircleGrid, a disc sits in every cell its bounding box overlaps, so a ray needs only
// the cells it passes through. Here both kinds share one grid, and each cell keeps its discs
// as structure of arrays (x, y, radius, key) in groups of kLanes, so the caster tests four at
// a time. Every cell has the same capacity, a multiple of kLanes, grown for all cells when
// one overflows; unused lanes hold NaN centres, which every comparison of the disc test
// rejects.
//
// A key names a disc and its kind: rank << 28 | index, rank 1 for robots and 2 for tokens
// (the ranks of NearestHit, so walls 0 < robots 1 < tokens 2 break ties).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace swarmsim {

class RayGrid {
 public:
  static constexpr int kLanes = 4;
  static constexpr int kRankShift = 28;
  static constexpr int32_t kIndexMask = (1 << kRankShift) - 1;
  static constexpr int32_t kNoKey = -1;

  // where a disc was inserted (16 bytes)
  struct Entry {
    float x, y, r;
    int32_t key;
  };
  // one cell's discs: count of them, each array capacity() long (16-byte aligned)
  struct CellView {
    const float *x, *y, *r;
    const int32_t* key;
    int count;
  };

  static int32_t robotKey(int32_t robot) { return (1 << kRankShift) | robot; }
  static int32_t tokenKey(int32_t token) { return (2 << kRankShift) | token; }
  static int rankOf(int32_t key) { return key >> kRankShift; }
  static int32_t indexOf(int32_t key) { return key & kIndexMask; }

  RayGrid() = default;
  RayGrid(float width, float height, float cellSize) { reset(width, height, cellSize); }

  void reset(float width, float height, float cellSize) {
    cell_ = cellSize;
    inv_ = 1.0f / cellSize;
    nx_ = std::max(1, static_cast<int>(std::ceil(width / cellSize)));
    ny_ = std::max(1, static_cast<int>(std::ceil(height / cellSize)));
    count_.assign(static_cast<size_t>(nx_) * ny_, 0);
    layout(kInitialCapacity);
    where_[0].clear();
    where_[1].clear();
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  float cellSize() const { return cell_; }
  int capacity() const { return capacity_; }
  int cellX(float x) const { return std::clamp(static_cast<int>(x * inv_), 0, nx_ - 1); }
  int cellY(float y) const { return std::clamp(static_cast<int>(y * inv_), 0, ny_ - 1); }
  // cell c = cy * nx() + cx
  int count(int c) const { return count_[c]; }
  CellView cell(int c) const {
    const float* base = lanes_.data() + static_cast<size_t>(c) * 4 * capacity_;
    return {base, base + capacity_, base + 2 * capacity_,
            reinterpret_cast<const int32_t*>(base + 3 * capacity_), count_[c]};
  }

  bool contains(int32_t key) const {
    const auto& where = whereOf(key);
    const size_t i = static_cast<size_t>(indexOf(key));
    return i < where.size() && where[i].key != kNoKey;
  }

  // the disc KEY of radius R centred at (x, y) goes into every cell its bounding box overlaps
  void insert(int32_t key, float x, float y, float r) {
    auto& where = whereOf(key);
    const size_t i = static_cast<size_t>(indexOf(key));
    if (i >= where.size()) where.resize(i + 1, Entry{0, 0, 0, kNoKey});
    where[i] = Entry{x, y, r, key};
    forCells(x, y, r, [&](int c) { add(c, Entry{x, y, r, key}); });
  }
  void remove(int32_t key) {
    Entry& at = whereOf(key)[static_cast<size_t>(indexOf(key))];
    forCells(at.x, at.y, at.r, [&](int c) { drop(c, key); });
    at.key = kNoKey;
  }
  // robots 0..count-1, of radius R, at new centres: a disc that stays in the same cells is
  // updated in place, one that changes cells leaves and enters
  void moveRobots(const float* x, const float* y, int count, float r) {
    for (int32_t i = 0; i < count; ++i) {
      const int32_t key = robotKey(i);
      if (!contains(key)) {
        insert(key, x[i], y[i], r);
        continue;
      }
      Entry& at = where_[0][static_cast<size_t>(i)];
      if (at.x == x[i] && at.y == y[i]) continue;
      if (sameCells(at.x, at.y, x[i], y[i], r)) {
        forCells(x[i], y[i], r, [&](int c) { update(c, key, x[i], y[i]); });
        at.x = x[i];
        at.y = y[i];
      } else {
        remove(key);
        insert(key, x[i], y[i], r);
      }
    }
  }

 private:
  std::vector<Entry>& whereOf(int32_t key) { return where_[rankOf(key) == 1 ? 0 : 1]; }
  const std::vector<Entry>& whereOf(int32_t key) const {
    return where_[rankOf(key) == 1 ? 0 : 1];
  }

  template <class F>
  void forCells(float x, float y, float r, F&& f) const {
    const int x0 = cellX(x - r), x1 = cellX(x + r);
    const int y0 = cellY(y - r), y1 = cellY(y + r);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) f(cy * nx_ + cx);
  }
  bool sameCells(float ax, float ay, float bx, float by, float r) const {
    return cellX(ax - r) == cellX(bx - r) && cellX(ax + r) == cellX(bx + r) &&
           cellY(ay - r) == cellY(by - r) && cellY(ay + r) == cellY(by + r);
  }

  static constexpr int kInitialCapacity = 8;

  float* x(int c) { return lanes_.data() + static_cast<size_t>(c) * 4 * capacity_; }
  float* y(int c) { return x(c) + capacity_; }
  float* r(int c) { return x(c) + 2 * capacity_; }
  int32_t* key(int c) { return reinterpret_cast<int32_t*>(x(c) + 3 * capacity_); }
  void set(int c, int lane, const Entry& e) {
    x(c)[lane] = e.x;
    y(c)[lane] = e.y;
    r(c)[lane] = e.r;
    key(c)[lane] = e.key;
  }
  Entry get(int c, int lane) { return {x(c)[lane], y(c)[lane], r(c)[lane], key(c)[lane]}; }
  // every cell at CAPACITY lanes, keeping what they hold; the rest empty
  void layout(int capacity) {
    const std::vector<float> old = lanes_;
    const int before = capacity_;
    capacity_ = capacity;
    lanes_.assign(count_.size() * 4 * static_cast<size_t>(capacity), 0.0f);
    for (size_t c = 0; c < count_.size(); ++c) {
      for (int lane = 0; lane < capacity; ++lane) set(static_cast<int>(c), lane, kEmpty);
      for (int lane = 0; lane < count_[c]; ++lane) {
        const float* base = old.data() + c * 4 * before;
        int32_t k;
        std::memcpy(&k, base + 3 * before + lane, sizeof k);
        set(static_cast<int>(c), lane,
            Entry{base[lane], base[before + lane], base[2 * before + lane], k});
      }
    }
  }
  void add(int c, const Entry& e) {
    if (count_[c] == capacity_) layout(capacity_ + 2 * kLanes);
    set(c, count_[c]++, e);
  }
  // the last disc of the cell fills the hole
  void drop(int c, int32_t k) {
    const int last = --count_[c];
    int lane = 0;
    while (key(c)[lane] != k) ++lane;
    set(c, lane, get(c, last));
    set(c, last, kEmpty);
  }
  void update(int c, int32_t k, float px, float py) {
    int lane = 0;
    while (key(c)[lane] != k) ++lane;
    x(c)[lane] = px;
    y(c)[lane] = py;
  }

  static constexpr Entry kEmpty{std::numeric_limits<float>::quiet_NaN(),
                                std::numeric_limits<float>::quiet_NaN(), 0.0f, kNoKey};

  float cell_ = 1, inv_ = 1;
  int nx_ = 1, ny_ = 1;
  int capacity_ = 0;            // lanes per cell, a multiple of kLanes, the same for all
  std::vector<int> count_;      // discs in each cell
  // cell c: x, y, radius and key arrays of capacity_ lanes each, from 4 c capacity_
  std::vector<float> lanes_;
  std::vector<Entry> where_[2];  // robots, tokens: where each was inserted
};

}  // namespace swarmsim
