// ray_grid_moves.cpp — RayGrid's robots moved to their new centres (once a step, the whole
// swarm) and its cells regrown: the grid's members that loop over robots or cells, out of
// line; what they call per disc, and what the queries and the lane walk read, stays inline in
// ray_grid.h.
#include "spatial/ray_grid.h"

namespace swarmsim {

void RayGrid::moveRobots(const float* x, const float* y, int count, float r) {
  // the cells of every robot's new box first, in a loop the compiler vectorises: its columns
  // and its rows, each pair packed as first | last << 16 (cellBoxes)
  const size_t n = static_cast<size_t>(std::max(count, 0));
  if (boxColumns_.size() < n) {
    boxColumns_.resize(n);
    boxRows_.resize(n);
  }
  cellBoxes(x, y, count, r, boxColumns_.data(), boxRows_.data());
  for (int32_t i = 0; i < count; ++i) {
    const size_t robot = static_cast<size_t>(i);
    if (contains(robotKey(i))) {
      Entry& at = where_[0][robot];
      if (at.x == x[i] && at.y == y[i]) continue;
      const RobotSlots& slots = robotSlots_[robot];
      if (boxColumns_[robot] == slots.columns && boxRows_[robot] == slots.rows &&
          slots.count >= 0) {
        // the same cells, its lanes known: all kSlots centres written, those past its count
        // into the spare group (no branch on how many cells the robot spans, a coin flip)
        Group* groups = groups_.data();
        const size_t spare = groups_.size() - 1;
        for (int k = 0; k < RobotSlots::kSlots; ++k) {
          const bool used = k < slots.count;
          const size_t group =
              used ? groupBase(slots.cell[k]) + static_cast<size_t>(slots.lane[k] / kLanes) : spare;
          const int lane = used ? slots.lane[k] % kLanes : 0;
          groups[group].x[lane] = x[i];
          groups[group].y[lane] = y[i];
        }
        at.x = x[i];
        at.y = y[i];
        continue;
      }
    }
    moveRobotOtherwise(i, x[i], y[i], r, boxColumns_[robot], boxRows_[robot]);
  }
}

void RayGrid::moveRobotsInPlace(const int32_t* robots, int begin, int end, const float* x,
                                const float* y, float r, uint8_t* left) {
  Group* groups = groups_.data();
  for (int k = begin; k < end; ++k) {
    const int32_t i = robots[k];
    const size_t robot = static_cast<size_t>(i);
    if (!contains(robotKey(i))) {
      left[robot] = 1;
      continue;
    }
    Entry& at = where_[0][robot];
    if (at.x == x[i] && at.y == y[i]) continue;
    const RobotSlots& slots = robotSlots_[robot];
    uint32_t columns = 0, rows = 0;
    cellBoxes(x + i, y + i, 1, r, &columns, &rows);
    if (columns != slots.columns || rows != slots.rows || slots.count < 0) {
      left[robot] = 1;
      continue;
    }
    // (its used slots only: the spare group is written by no thread)
    for (int s = 0; s < slots.count; ++s) {
      Group& g = groups[groupBase(slots.cell[s]) + static_cast<size_t>(slots.lane[s] / kLanes)];
      g.x[slots.lane[s] % kLanes] = x[i];
      g.y[slots.lane[s] % kLanes] = y[i];
    }
    at.x = x[i];
    at.y = y[i];
  }
}

void RayGrid::moveRobotsLeft(const float* x, const float* y, int count, float r, uint8_t* left) {
  for (int32_t i = 0; i < count; ++i) {
    const size_t robot = static_cast<size_t>(i);
    if (left[robot] == 0) continue;
    left[robot] = 0;
    uint32_t columns = 0, rows = 0;
    cellBoxes(x + i, y + i, 1, r, &columns, &rows);
    moveRobotOtherwise(i, x[i], y[i], r, columns, rows);
  }
}

void RayGrid::moveRobotOtherwise(int32_t i, float x, float y, float r, uint32_t columns,
                                 uint32_t rows) {
  const int32_t key = robotKey(i);
  if (!contains(key)) {
    insert(key, x, y, r);
    return;
  }
  Entry& at = where_[0][static_cast<size_t>(i)];
  const RobotSlots& slots = robotSlots_[static_cast<size_t>(i)];
  if (columns != slots.columns || rows != slots.rows) {
    moveAcross(key, at, x, y, r);
  } else {
    forCells(x, y, r, [&](int c) { update(c, key, x, y); });
  }
  at.x = x;
  at.y = y;
}

void RayGrid::moveAcross(int32_t key, const Entry& at, float x, float y, float r) {
  const int ox0 = cellX(at.x - r), ox1 = cellX(at.x + r);
  const int oy0 = cellY(at.y - r), oy1 = cellY(at.y + r);
  const int nx0 = cellX(x - r), nx1 = cellX(x + r);
  const int ny0 = cellY(y - r), ny1 = cellY(y + r);
  RobotSlots& slots = slotsOf(key);
  const RobotSlots old = slots;  // (its lanes in the cells it keeps: no drop moves them)
  for (int cy = oy0; cy <= oy1; ++cy) {
    for (int cx = ox0; cx <= ox1; ++cx) {
      if (cx < nx0 || cx > nx1 || cy < ny0 || cy > ny1) drop(cy * cells_.nx + cx, key);
    }
  }
  // (its slots written anew: the kept cells first, then the new ones as they are added)
  slots.count = 0;
  for (int cy = oy0; cy <= oy1; ++cy) {
    for (int cx = ox0; cx <= ox1; ++cx) {
      if (cx < nx0 || cx > nx1 || cy < ny0 || cy > ny1) continue;
      const int c = cy * cells_.nx + cx;
      const int known = old.laneIn(c);
      const int lane = known >= 0 ? known : laneOf(c, key);
      setCentre(c, lane, x, y);
      slots.add(c, lane);
    }
  }
  const Entry moved{x, y, at.r, key};
  for (int cy = ny0; cy <= ny1; ++cy) {
    for (int cx = nx0; cx <= nx1; ++cx) {
      if (cx < ox0 || cx > ox1 || cy < oy0 || cy > oy1) add(cy * cells_.nx + cx, moved);
    }
  }
  // (slots still refers to the robot's entry: adding a robot's disc never grows the slots)
  slots.columns = packedSpan(nx0, nx1);
  slots.rows = packedSpan(ny0, ny1);
}

void RayGrid::relayout(int capacity) {
  std::vector<Group> old;
  old.swap(groups_);
  const int before = capacity_;
  capacity_ = capacity;
  // (and one spare group past the cells, which moveRobots writes where a robot has no slot)
  groups_.assign(groupBase(static_cast<int>(count_.size())) + 1, Group{});
  for (size_t c = 0; c < count_.size(); ++c) {
    const int cell = static_cast<int>(c);
    for (int lane = 0; lane < capacity; ++lane) set(cell, lane, kEmpty);
    const Group* from = old.data() + c * static_cast<size_t>(before / kLanes);
    for (int lane = 0; lane < count_[c]; ++lane) {
      set(cell, lane, from[lane / kLanes].entry(lane % kLanes));
    }
  }
  newEpoch();
}

}  // namespace swarmsim
