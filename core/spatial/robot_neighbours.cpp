// robot_neighbours.cpp — the cells of the neighbour query, rebuilt by a counting sort, and
// every robot's query at once.
#include "spatial/robot_neighbours.h"

#include <algorithm>
#include <stdexcept>

namespace swarmsim {

void RobotNeighbours::rebin(const float* x, const float* y, int count, float radius) {
  // the cell layout follows the radius (cells at least a body wide)
  if (radius_ != radius || start_.empty()) {
    layout_ = CellLayout(width_, height_, std::max(radius, robotRadius_));
    start_.resize(static_cast<size_t>(layout_.cells()) + 1);
    binnedX_.resize(static_cast<size_t>(count));
    binnedY_.resize(static_cast<size_t>(count));
    binnedId_.resize(static_cast<size_t>(count));
    cellOf_.resize(static_cast<size_t>(count));
    ids_.resize(static_cast<size_t>(count));
    radius_ = radius;
  }
  // count the robots per cell, shifted by one so the prefix sums become the cell starts
  std::fill(start_.begin(), start_.end(), 0);
  for (int i = 0; i < count; ++i) {
    const int c = layout_.cellY(y[i]) * layout_.nx + layout_.cellX(x[i]);
    cellOf_[i] = c;
    ++start_[c + 1];
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // scatter in ascending robot order (each cell's run ascends); start[c] ends at the next
  // cell's start, so shift it back afterwards
  for (int i = 0; i < count; ++i) {
    const size_t at = static_cast<size_t>(start_[cellOf_[i]]++);
    binnedX_[at] = x[i];
    binnedY_[at] = y[i];
    binnedId_[at] = i;
  }
  for (size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

int RobotNeighbours::candidates(const CellSpan& span) const {
  int n = 0;
  for (int cy = span.y0; cy <= span.y1; ++cy) {
    n += start_[cy * layout_.nx + span.x1 + 1] - start_[cy * layout_.nx + span.x0];
  }
  return n;
}

void RobotNeighbours::lists(const float* x, const float* y, int count, int64_t stamp, float radius,
                            NeighbourListStore& out) {
  if (listsStamp_ == stamp && listsRadius_ == radius && listsOut_ == &out) return;
  const size_t n = static_cast<size_t>(count);
  out.start.resize(n + 1);
  out.start[0] = 0;
  if (count <= kPairwiseRobots) {
    // a small swarm: the rows read out robot by robot
    refreshRows(x, y, count, stamp, radius);
    const int words = (count + 63) / 64;
    out.ids.clear();
    for (int robot = 0; robot < count; ++robot) {
      forEachRobotIn(withinRows_.data() + static_cast<size_t>(robot) * words, words,
                     [&](int32_t j) { out.ids.push_back(j); });
      out.start[static_cast<size_t>(robot) + 1] = static_cast<int32_t>(out.ids.size());
    }
  } else {
    // a larger one: each robot's query in the cells' order (robots ascending within a cell),
    // from the binned copies of the positions (the same floats), so that the next robot's
    // candidates are mostly this one's; unsorted, each robot's found robots kept in the
    // cells' order (foundStart_ by place in it)
    refreshCells(x, y, count, stamp, radius);
    foundStart_.resize(n + 1);
    placeOf_.resize(n);
    foundStart_[0] = 0;
    size_t at = 0;
    for (size_t p = 0; p < n; ++p) {
      const float bx = binnedX_[p], by = binnedY_[p];
      const int32_t robot = binnedId_[p];
      const CellSpan span = spanOf(bx, by, radius);
      const size_t room = at + static_cast<size_t>(candidates(span));
      if (found_.size() < room) found_.resize(std::max(room, 2 * found_.size()));
      int32_t* const last = collect(robot, bx, by, radius, span, found_.data() + at);
      const size_t size = static_cast<size_t>(last - (found_.data() + at));
      at += size;
      foundStart_[p + 1] = static_cast<int32_t>(at);
      out.start[static_cast<size_t>(robot) + 1] = static_cast<int32_t>(size);
    }
    // the lists by robot: robot i holds j when j's query found i (the relation is symmetric:
    // the same squared distance both ways), written for j ascending, so each list ascends
    // without a sort
    for (size_t r = 0; r < n; ++r) out.start[r + 1] += out.start[r];
    if (out.ids.size() < at) out.ids.resize(std::max(at, 2 * out.ids.size()));
    fill_.assign(out.start.begin(), out.start.end() - 1);
    for (size_t p = 0; p < n; ++p)
      placeOf_[static_cast<size_t>(binnedId_[p])] = static_cast<int32_t>(p);
    for (size_t j = 0; j < n; ++j) {
      const size_t p = static_cast<size_t>(placeOf_[j]);
      for (int32_t k = foundStart_[p]; k < foundStart_[p + 1]; ++k) {
        const size_t i = static_cast<size_t>(found_[static_cast<size_t>(k)]);
        out.ids[static_cast<size_t>(fill_[i]++)] = static_cast<int32_t>(j);
      }
    }
    // (every list filled to its end, else a query found a robot that did not find it)
    for (size_t r = 0; r < n; ++r) {
      if (fill_[r] != out.start[r + 1]) {
        throw std::logic_error("RobotNeighbours::lists: the neighbour relation is not symmetric");
      }
    }
  }
  listsStamp_ = stamp;
  listsRadius_ = radius;
  listsOut_ = &out;
}

}  // namespace swarmsim
