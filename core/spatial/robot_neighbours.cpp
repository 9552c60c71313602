// robot_neighbours.cpp — the cells of the neighbour query, rebuilt by a counting sort.
#include "spatial/robot_neighbours.h"

#include <algorithm>

namespace swarmsim {

void RobotNeighbours::rebin(const float* x, const float* y, int count, float radius) {
  // the cell layout follows the radius (cells at least a body wide)
  if (radius_ != radius || start_.empty()) {
    layout_ = CellLayout(width_, height_, std::max(radius, robotRadius_));
    start_.resize(static_cast<size_t>(layout_.cells()) + 1);
    binned_.resize(static_cast<size_t>(count));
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
  for (int i = 0; i < count; ++i) binned_[start_[cellOf_[i]]++] = BinnedRobot{x[i], y[i], i};
  for (size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace swarmsim
