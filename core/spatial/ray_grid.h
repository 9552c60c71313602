// ray_grid.h — robots and tokens by cell, laid out for 4-wide disc tests: the ray caster's,
// and the overlap queries of consumption and token placement.
//
// A disc sits in every cell its bounding box overlaps, so a ray needs only the cells it
// passes through (a 2D DDA), and an overlap query only the cells under its square. Both kinds
// share one grid, and each cell keeps its discs in groups of kLanes, each group one 64-byte
// cache line holding the four discs' x, y, radius and key as arrays (so a cell of up to four
// discs is one line, and the cells a ray walks stay in the first-level cache), tested four at
// a time. Every cell has the same capacity, a multiple of two groups (2 kLanes: the lane walk
// may test a cell's groups in pairs), grown for all cells when one overflows; unused lanes
// hold NaN centres, which every comparison of a disc test rejects.
//
// A key names a disc and its kind: rank << 28 | index, rank 1 for robots and 2 for tokens
// (the ranks of NearestHit, so walls 0 < robots 1 < tokens 2 break ties).
//
// The members that loop over the swarm's robots or over every cell (the moves, the regrowth)
// are in ray_grid_moves.cpp; what the queries and the lane walk read stays inline here.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "spatial/cell_layout.h"

#include "simd/simd.h"

namespace swarmsim {

// the ranks of RayGrid keys (and of NearestHit: walls 0 < robots 1 < tokens 2)
inline constexpr int kRobotRank = 1;
inline constexpr int kTokenRank = 2;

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
  // kLanes discs: one cache line (64 bytes)
  struct alignas(64) Group {
    float x[kLanes], y[kLanes], r[kLanes];
    int32_t key[kLanes];
    Entry entry(int lane) const { return {x[lane], y[lane], r[lane], key[lane]}; }
  };
  // one cell's discs: count of them, in capacity() / kLanes groups
  struct CellView {
    const Group* groups;
    int count;
    float x(int lane) const { return groups[lane / kLanes].x[lane % kLanes]; }
    float y(int lane) const { return groups[lane / kLanes].y[lane % kLanes]; }
    float r(int lane) const { return groups[lane / kLanes].r[lane % kLanes]; }
    int32_t key(int lane) const { return groups[lane / kLanes].key[lane % kLanes]; }
  };

  static int32_t robotKey(int32_t robot) { return (kRobotRank << kRankShift) | robot; }
  static int32_t tokenKey(int32_t token) { return (kTokenRank << kRankShift) | token; }
  static int rankOf(int32_t key) { return key >> kRankShift; }
  static int32_t indexOf(int32_t key) { return key & kIndexMask; }

  RayGrid() = default;
  RayGrid(float width, float height, float cellSize) { reset(width, height, cellSize); }

  void reset(float width, float height, float cellSize) {
    cells_ = CellLayout(width, height, cellSize);
    count_.assign(static_cast<size_t>(cells_.cells()), 0);
    relayout(kInitialCapacity);
    where_[0].clear();
    where_[1].clear();
    robotSlots_.clear();
  }

  int nx() const { return cells_.nx; }
  int ny() const { return cells_.ny; }
  float cellSize() const { return cells_.size; }
  const CellLayout& layout() const { return cells_; }
  int capacity() const { return capacity_; }
  int cellX(float x) const { return cells_.cellX(x); }
  int cellY(float y) const { return cells_.cellY(y); }
  // cell c = cy * nx() + cx
  CellView cell(int c) const { return {groups_.data() + groupBase(c), count_[c]}; }
  // the same as flat arrays: cell c's groups from groups() + c * groupsPerCell(), its count
  // at counts()[c]
  const Group* groups() const { return groups_.data(); }
  int groupsPerCell() const { return capacity_ / kLanes; }
  const int* counts() const { return count_.data(); }

  // what changed, for an index kept beside the grid (the lane walk's, core/sense/lane_index.h):
  // the cells whose count crossed a multiple of kLanes (a group came into use or went out of
  // it), in order, since the epoch began. A new epoch begins at reset(), when every cell's
  // capacity grows, and when the list would outgrow one entry per cell: then any cell may
  // have changed. (A disc that only moves within its cells changes no count)
  uint64_t epoch() const { return epoch_; }
  const std::vector<int32_t>& groupChanges() const { return groupChanges_; }

  // calls f(key, d2) for each disc of rank RANK (1 robots, 2 tokens) whose centre is closer
  // than its radius + EXTRA to (x, y), d2 the squared distance, as dx * dx + dy * dy in
  // float; a disc may come more than once (once per cell it shares with the query square)
  template <class F>
  void forEachOverlapping(float x, float y, float extra, int rank, F&& f) const {
    forEachOverlappingDisc(x, y, extra, rank,
                           [&f](int32_t key, float d2, float, float) { f(key, d2); });
  }
  // the same, calling f(key, d2, cx, cy) with the disc's centre (cx, cy) as inserted or last
  // moved: read from the line the test read, where a disc's own arrays would be a miss each
  template <class F>
  void forEachOverlappingDisc(float x, float y, float extra, int rank, F&& f) const {
    // a disc reaching the circle of radius EXTRA overlaps the square around it with its box
    forCells(x, y, extra, [&](int c) {
      const CellView cell = this->cell(c);
      for (int first = 0; first < cell.count; first += kLanes) {
        const Group& g = cell.groups[first / kLanes];
#if SWARMSIM_SIMD_SSE2
        // four at a time; the lanes that overlap, then each of those
        const __m128 dx = _mm_sub_ps(_mm_load_ps(g.x), _mm_set1_ps(x));
        const __m128 dy = _mm_sub_ps(_mm_load_ps(g.y), _mm_set1_ps(y));
        const __m128 d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
        const __m128 reach = _mm_add_ps(_mm_load_ps(g.r), _mm_set1_ps(extra));
        const __m128i keys = _mm_load_si128(reinterpret_cast<const __m128i*>(g.key));
        const __m128i ranks = _mm_srai_epi32(keys, kRankShift);
        const __m128 wanted =
            _mm_and_ps(_mm_cmplt_ps(d2, _mm_mul_ps(reach, reach)),
                       _mm_castsi128_ps(_mm_cmpeq_epi32(ranks, _mm_set1_epi32(rank))));
        unsigned lanes = static_cast<unsigned>(_mm_movemask_ps(wanted));
        if (lanes == 0) continue;
        alignas(16) float distances[kLanes];
        _mm_store_ps(distances, d2);
        while (lanes != 0) {
          const int lane = __builtin_ctz(lanes);
          lanes &= lanes - 1;
          f(g.key[lane], distances[lane], g.x[lane], g.y[lane]);
        }
#else
        for (int lane = 0; lane < std::min(kLanes, cell.count - first); ++lane) {
          if (rankOf(g.key[lane]) != rank) continue;
          const float dx = g.x[lane] - x, dy = g.y[lane] - y;
          const float d2 = dx * dx + dy * dy;
          const float reach = g.r[lane] + extra;
          if (d2 < reach * reach) f(g.key[lane], d2, g.x[lane], g.y[lane]);
        }
#endif
      }
    });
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
    if (rankOf(key) == kRobotRank) {
      RobotSlots& slots = slotsOf(key);
      cellBoxes(&x, &y, 1, r, &slots.columns, &slots.rows);
    }
  }
  void remove(int32_t key) {
    Entry& at = whereOf(key)[static_cast<size_t>(indexOf(key))];
    forCells(at.x, at.y, at.r, [&](int c) { drop(c, key); });
    at.key = kNoKey;
  }
  // robots 0..count-1, of radius R, at new centres: a disc that stays in the same cells is
  // updated in place, one that changes cells leaves and enters
  void moveRobots(const float* x, const float* y, int count, float r);

  // moveRobots in two parts, the first for threads: robots ROBOTS[begin, end) (indices, each
  // listed once) that moved within the same cells, their lanes known, are moved in place,
  // and the others that moved are flagged, LEFT[i] = 1. A call writes only its robots'
  // lanes, entries and flags, so calls on ranges of distinct robots may run at once (the grid
  // changing in no other way meanwhile); then moveRobotsLeft moves the flagged ones in index
  // order, and the grid is as moveRobots leaves it (a robot moved in place changes no count
  // and no other robot's lane, so moving it first changes nothing else)
  void moveRobotsInPlace(const int32_t* robots, int begin, int end, const float* x, const float* y,
                         float r, uint8_t* left);
  void moveRobotsLeft(const float* x, const float* y, int count, float r, uint8_t* left);

 private:
  // robot I (radius R), not moved in place, to (X, Y), its new box's COLUMNS and ROWS
  // (cellBoxes): inserted when the grid does not hold it, else across cells when its box
  // changed, else its lanes searched for in its cells
  void moveRobotOtherwise(int32_t i, float x, float y, float r, uint32_t columns, uint32_t rows);
  // robot KEY, at AT, moves to (X, Y) into other cells: it leaves the cells of its old box
  // that the new one does not cover, is moved in place in the cells both cover, and joins the
  // new ones (one cell or two touched where removing and inserting touched all, up to eight)
  void moveAcross(int32_t key, const Entry& at, float x, float y, float r);

  // the index of rank RANK's kind in where_: robots 0, tokens 1
  static int kindOf(int rank) {
    return rank == kRobotRank ? 0 : 1;
  }
  std::vector<Entry>& whereOf(int32_t key) {
    return where_[kindOf(rankOf(key))];
  }
  const std::vector<Entry>& whereOf(int32_t key) const {
    return where_[kindOf(rankOf(key))];
  }

  template <class F>
  void forCells(float x, float y, float r, F&& f) const {
    const int x0 = cellX(x - r), x1 = cellX(x + r);
    const int y0 = cellY(y - r), y1 = cellY(y + r);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) f(cy * cells_.nx + cx);
  }
  // a span of columns or rows, FIRST to LAST, as one number: first | last << 16
  static uint32_t packedSpan(int first, int last) {
    return static_cast<uint32_t>(first) | static_cast<uint32_t>(last) << 16;
  }
  // the columns and rows of the boxes of discs of radius R at X[i], Y[i], i < COUNT, each
  // span packed (packedSpan)
  void cellBoxes(const float* x, const float* y, int count, float r, uint32_t* columns,
                 uint32_t* rows) const {
    const CellLayout cells = cells_;
    for (int i = 0; i < count; ++i) {
      columns[i] = packedSpan(cells.cellX(x[i] - r), cells.cellX(x[i] + r));
      rows[i] = packedSpan(cells.cellY(y[i] - r), cells.cellY(y[i] + r));
    }
  }

  // (grown two groups at a time, so that a cell's groups come in pairs)
  static constexpr int kInitialCapacity = 2 * kLanes;

  // where cell c's first group is
  size_t groupBase(int c) const {
    return static_cast<size_t>(c) * static_cast<size_t>(capacity_ / kLanes);
  }
  Group& groupOf(int c, int lane) {
    return groups_[groupBase(c) + lane / kLanes];
  }
  void set(int c, int lane, const Entry& e) {
    Group& g = groupOf(c, lane);
    const int l = lane % kLanes;
    g.x[l] = e.x;
    g.y[l] = e.y;
    g.r[l] = e.r;
    g.key[l] = e.key;
  }
  Entry get(int c, int lane) {
    return groupOf(c, lane).entry(lane % kLanes);
  }
  int32_t keyAt(int c, int lane) {
    return groupOf(c, lane).key[lane % kLanes];
  }
  // the count of cell C changed between FROM and FROM + 1 discs: listed when a group came
  // into use or went out of it (groupChanges), or a new epoch when the list is full
  void countChanged(int c, int from) {
    if (from == 0 || from % kLanes != 0) return;
    if (groupChanges_.size() < count_.size()) {
      groupChanges_.push_back(c);
    } else {
      newEpoch();
    }
  }
  void newEpoch() {
    ++epoch_;
    groupChanges_.clear();
  }
  // every cell at CAPACITY lanes, keeping what they hold; the rest empty
  void relayout(int capacity);
  void add(int c, const Entry& e) {
    if (count_[c] == capacity_) relayout(capacity_ + 2 * kLanes);
    if (rankOf(e.key) == kRobotRank) slotsOf(e.key).add(c, count_[c]);
    set(c, count_[c]++, e);
    countChanged(c, count_[c] - 1);
  }
  // the lane of cell C holding key K (which it holds), four keys at a time
  int laneOf(int c, int32_t k) {
#if SWARMSIM_SIMD_SSE2
    const Group* g = groups_.data() + groupBase(c);
    const __m128i key = _mm_set1_epi32(k);
    for (int first = 0;; first += kLanes, ++g) {
      const __m128i keys = _mm_load_si128(reinterpret_cast<const __m128i*>(g->key));
      const unsigned at =
          static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(keys, key))));
      if (at != 0) return first + __builtin_ctz(at);
    }
#else
    int lane = 0;
    while (keyAt(c, lane) != k) ++lane;
    return lane;
#endif
  }
  // the last disc of the cell fills the hole (a robot moved so is told its new lane)
  void drop(int c, int32_t k) {
    const int last = --count_[c];
    countChanged(c, last);
    const int lane = laneOf(c, k);
    const Entry moved = get(c, last);
    set(c, lane, moved);
    set(c, last, kEmpty);
    if (rankOf(k) == kRobotRank) slotsOf(k).count = 0;  // (remove() drops it from all its cells)
    if (lane != last && rankOf(moved.key) == kRobotRank) slotsOf(moved.key).moved(c, last, lane);
  }
  void update(int c, int32_t k, float px, float py) {
    setCentre(c, laneOf(c, k), px, py);
  }
  // the disc in lane LANE of cell C now centred at (PX, PY)
  void setCentre(int c, int lane, float px, float py) {
    Group& g = groupOf(c, lane);
    g.x[lane % kLanes] = px;
    g.y[lane % kLanes] = py;
  }

  // where a robot sits: up to kSlots (cell, lane) pairs, one per cell of its box; count -1 when
  // the box spans more cells (then its lanes are searched). Lanes survive relayout().
  struct RobotSlots {
    static constexpr int kSlots = 4;
    int32_t cell[kSlots] = {}, lane[kSlots] = {};
    int count = 0;
    // the columns and rows of the cells it sits in, as packedSpan() packs them
    uint32_t columns = 0, rows = 0;
    void add(int c, int l) {
      if (count < 0) return;
      if (count == kSlots) {
        count = -1;
        return;
      }
      cell[count] = c;
      lane[count] = l;
      ++count;
    }
    // its lane in cell C, or -1 when not known
    int laneIn(int c) const {
      for (int k = 0; k < count; ++k) {
        if (cell[k] == c) return lane[k];
      }
      return -1;
    }
    void moved(int c, int from, int to) {
      for (int k = 0; k < count; ++k) {
        if (cell[k] == c && lane[k] == from) lane[k] = to;
      }
    }
  };
  RobotSlots& slotsOf(int32_t key) {
    const size_t i = static_cast<size_t>(indexOf(key));
    if (i >= robotSlots_.size()) robotSlots_.resize(i + 1);
    return robotSlots_[i];
  }

  static constexpr Entry kEmpty{std::numeric_limits<float>::quiet_NaN(),
                                std::numeric_limits<float>::quiet_NaN(), 0.0f, kNoKey};

  CellLayout cells_;
  int capacity_ = 0;        // lanes per cell, a multiple of 2 kLanes, the same for all
  std::vector<int> count_;  // discs in each cell
  // cell c: capacity_ / kLanes groups from groupBase(c)
  std::vector<Group> groups_;
  uint64_t epoch_ = 0;                  // counts the epochs of groupChanges_
  std::vector<int32_t> groupChanges_;   // cells, in the order their groups in use changed
  std::vector<Entry> where_[2];         // robots, tokens: where each was inserted
  std::vector<RobotSlots> robotSlots_;  // per robot index
  std::vector<uint32_t> boxColumns_, boxRows_;  // moveRobots' scratch: the new boxes
};

}  // namespace swarmsim
