// robot_neighbours.h — which robots are within a radius of a robot (the plugins' neighbour
// query, WorldView::neighbors), asked many times per iteration with one radius.
//
// A swarm of up to kPairwiseRobots robots tests every pair once per positions and radius, on
// the first query after they change (robotsWithinAll: each robot's neighbours a row of bits,
// the same distances as robot against robot, so the same sets), and a query reads its row. A
// larger one bins the robot centres in cells as large as the radius (a communication range
// spans 3x3 cells instead of 9x9 body-sized ones): one flat array in cell order, robots
// ascending within a cell, so a row of cells is one contiguous run, rebuilt by a counting
// sort on the first query after the positions change; a query collects the robots in range
// from the cells' runs and sorts those few. Both give the same set in the same (ascending)
// order. Every robot's lists at once (lists, WorldView::neighbourLists) are the same queries
// made in the cells' order, so that one robot's candidates are still in cache for the next,
// and turned into ascending lists by symmetry instead of sorted.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "spatial/cell_layout.h"
#include "spatial/robot_proximity.h"
#include "swarmsim/plugin.h"

namespace swarmsim {

class RobotNeighbours {
 public:
  // an arena of WIDTH x HEIGHT px, robots of radius ROBOTRADIUS (the smallest cell)
  RobotNeighbours(float width, float height, float robotRadius)
      : width_(width), height_(height), robotRadius_(robotRadius) {}

  // into OUT, ascending: the robots other than ROBOT whose centre is within RADIUS of its own
  // (dx * dx + dy * dy <= radius * radius in float), of COUNT robots at X[i], Y[i]. STAMP names
  // the positions (the iteration): the structure is rebuilt when it or the radius changes
  // (always inlined: the plugins ask it for every robot, often, through WorldView::neighbors,
  // and a call into it, with its row reader, cost 7% of mEDEA_rf's observe phase)
  [[gnu::always_inline]] void query(const float* x, const float* y, int count, int64_t stamp,
                                    int robot, float radius, std::vector<int>& out);
  // every robot's query at once into OUT (NeighbourLists; a large swarm's made in the cells'
  // order, each list then written ascending without a sort); kept until the stamp or the
  // radius changes
  void lists(const float* x, const float* y, int count, int64_t stamp, float radius,
             NeighbourListStore& out);
  // the positions moved under the same stamp: the next query rebuilds
  void positionsMoved() {
    stamp_ = -1;
    listsStamp_ = -1;
  }

 private:
  void rebin(const float* x, const float* y, int count, float radius);
  // the rows and the cells current for STAMP and RADIUS
  void refreshRows(const float* x, const float* y, int count, int64_t stamp, float radius);
  void refreshCells(const float* x, const float* y, int count, int64_t stamp, float radius);
  // the columns X0..X1 and rows Y0..Y1 of cells that hold every robot within RADIUS of
  // (PX, PY) (a large swarm's cells)
  struct CellSpan {
    int x0, x1, y0, y1;
  };
  CellSpan spanOf(float px, float py, float radius) const;
  // the robots in SPAN's cells, those collect tests
  int candidates(const CellSpan& span) const;
  // the robots in range of ROBOT at (PX, PY), SPAN its spanOf, unsorted, written from OUT on;
  // returns the end
  [[gnu::always_inline]] int32_t* collect(int robot, float px, float py, float radius,
                                          const CellSpan& span, int32_t* out) const;
  // sorts [FIRST, LAST) ascending (a query's few robots)
  static void sortFew(int32_t* first, int32_t* last);

  static constexpr float kReachMargin = 1.0f;  // px (see spanOf)
  float width_, height_, robotRadius_;
  CellLayout layout_;
  // cell c (row-major) holds the robots binnedId_[start_[c], start_[c + 1]), centred at
  // binnedX_, binnedY_ of the same places
  std::vector<int32_t> start_;
  std::vector<float> binnedX_, binnedY_;
  std::vector<int32_t> binnedId_;
  std::vector<int32_t> cellOf_;  // each robot's cell, kept between the count and the scatter
  std::vector<int32_t> ids_;     // a query's neighbours (room for every robot)
  // a small swarm's neighbours, robot i's the bits of row i (robotsWithinAll)
  std::vector<uint64_t> withinRows_;
  // the positions and radius the cells or the rows hold (-1: none yet)
  int64_t stamp_ = -1;
  float radius_ = 0;
  // what the last lists were made for (-1: none, or stale)
  int64_t listsStamp_ = -1;
  float listsRadius_ = 0;
  const NeighbourListStore* listsOut_ = nullptr;
  // lists' scratch: each robot's found robots in the cells' order, its place in that order,
  // and each list's next free slot
  std::vector<int32_t> found_, foundStart_, placeOf_, fill_;
};

inline void RobotNeighbours::query(const float* x, const float* y, int count, int64_t stamp,
                                   int robot, float radius, std::vector<int>& out) {
  out.clear();
  // a small swarm: every pair tested once per positions and radius, each robot's neighbours a
  // row of bits read out in ascending order
  if (count <= kPairwiseRobots) {
    refreshRows(x, y, count, stamp, radius);
    const int words = (count + 63) / 64;
    forEachRobotIn(withinRows_.data() + static_cast<size_t>(robot) * words, words,
                   [&](int32_t j) { out.push_back(j); });
    return;
  }
  // the cells of these positions, in cells of the query radius
  refreshCells(x, y, count, stamp, radius);
  int32_t* const first = ids_.data();
  const float px = x[robot], py = y[robot];
  int32_t* const last = collect(robot, px, py, radius, spanOf(px, py, radius), first);
  // ascending: each cell's run ascends, the few runs are merged by insertion (a crowd by a
  // sort; either costs the found robots only, where marking them as bits cost a word per 64
  // robots of the swarm per query, the part of a 10,000-robot step that grew with the swarm)
  sortFew(first, last);
  out.assign(first, last);
}

inline void RobotNeighbours::refreshRows(const float* x, const float* y, int count, int64_t stamp,
                                         float radius) {
  if (stamp_ == stamp && radius_ == radius) return;
  const int words = (count + 63) / 64;
  withinRows_.resize(static_cast<size_t>(count) * static_cast<size_t>(words));
  robotsWithinAll(x, y, count, radius * radius, words, withinRows_.data());
  stamp_ = stamp;
  radius_ = radius;
}

inline void RobotNeighbours::refreshCells(const float* x, const float* y, int count, int64_t stamp,
                                          float radius) {
  if (stamp_ == stamp && radius_ == radius) return;
  rebin(x, y, count, radius);
  stamp_ = stamp;
}

inline RobotNeighbours::CellSpan RobotNeighbours::spanOf(float px, float py, float radius) const {
  // the cells the square [x-r, x+r] x [y-r, y+r] touches. (reach: a pixel more than the
  // radius, so that no rounding of px - radius leaves out a cell holding a robot in range;
  // the relation stays symmetric, as lists needs)
  const float reach = radius + kReachMargin;
  return {layout_.cellX(px - reach), layout_.cellX(px + reach), layout_.cellY(py - reach),
          layout_.cellY(py + reach)};
}

inline int32_t* RobotNeighbours::collect(int robot, float px, float py, float radius,
                                         const CellSpan& span, int32_t* out) const {
  // every robot in the span's rows of cells, tested by distance (a row of cells is one run
  // of the binned robots, tested sixteen at a time)
  const float r2 = radius * radius;
  int32_t* next = out;
  for (int cy = span.y0; cy <= span.y1; ++cy) {
    const int32_t first = start_[cy * layout_.nx + span.x0];
    const int32_t last = start_[cy * layout_.nx + span.x1 + 1];
    next += robotsInRunWithin(binnedX_.data() + first, binnedY_.data() + first,
                              binnedId_.data() + first, last - first, px, py, r2, robot, next);
  }
  return next;
}

inline void RobotNeighbours::sortFew(int32_t* first, int32_t* last) {
  if (last - first > 48) {
    std::sort(first, last);
    return;
  }
  for (int32_t* i = first + 1; i < last; ++i) {
    const int32_t v = *i;
    int32_t* j = i;
    for (; j > first && j[-1] > v; --j) *j = j[-1];
    *j = v;
  }
}

}  // namespace swarmsim
