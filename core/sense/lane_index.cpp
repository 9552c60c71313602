// lane_index.cpp — the lane walk's words, built whole or kept up to date from the grid's list.
#include "sense/lane_index.h"

namespace swarmsim {

void LaneIndex::build(const RayGrid& grid, const uint8_t* wallCells, int32_t* out) {
  const int per = grid.groupsPerCell(), cells = grid.nx() * grid.ny();
  const int* counts = grid.counts();
  for (int c = 0; c < cells; ++c) {
    const bool near = wallCells == nullptr || wallCells[c] != 0;
    int32_t* words = out + static_cast<size_t>(c) * static_cast<size_t>(per);
    for (int g = 0; g < per; ++g) words[g] = word(g, counts[c], near);
  }
}

void LaneIndex::follow(const RayGrid& grid, const uint8_t* wallCells) {
  const std::vector<int32_t>& changes = grid.groupChanges();
  if (!built_ || grid_ != &grid || wallCells_ != wallCells || epoch_ != grid.epoch()) {
    // a new grid, flags or epoch: every word
    words_.resize(static_cast<size_t>(grid.nx()) * static_cast<size_t>(grid.ny()) *
                  static_cast<size_t>(grid.groupsPerCell()));
    build(grid, wallCells, words_.data());
    multiGroupCells_ = multiGroupCellsOf(grid);
    grid_ = &grid;
    wallCells_ = wallCells;
    epoch_ = grid.epoch();
    built_ = true;
  } else {
    // the cells listed since (the list only grows within an epoch)
    for (size_t k = seen_; k < changes.size(); ++k) update(grid, changes[k]);
  }
  seen_ = changes.size();
}

int LaneIndex::multiGroupCellsOf(const RayGrid& grid) {
  const int cells = grid.nx() * grid.ny();
  const int* counts = grid.counts();
  int multi = 0;
  // (as update() counts them: group 0's word, whether a further group holds discs)
  for (int c = 0; c < cells; ++c) multi += word(0, counts[c], false) & 1;
  return multi;
}

void LaneIndex::update(const RayGrid& grid, int c) {
  const int per = grid.groupsPerCell();
  const bool near = wallCells_ == nullptr || wallCells_[c] != 0;
  int32_t* words = words_.data() + static_cast<size_t>(c) * static_cast<size_t>(per);
  // (group 0's word says whether a further group holds discs: the cell's count, then and now)
  multiGroupCells_ -= words[0] & 1;
  for (int g = 0; g < per; ++g) words[g] = word(g, grid.counts()[c], near);
  multiGroupCells_ += words[0] & 1;
}

}  // namespace swarmsim
