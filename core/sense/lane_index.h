// lane_index.h — the lane walk's word for every group of a RayGrid: whether the cell holds
// discs in a further group, and whether the cell is near a wall.
//
// Derived from the grid's counts and the caster's wall cells, and kept beside the grid, not in
// it: follow() brings the words up to date from the grid's list of cells whose groups in use
// changed (RayGrid::groupChanges), a few cells a step, and builds them all again only in a new
// epoch of the grid (a reset, a capacity grown). A cast on a grid the index does not follow,
// or changed since, builds its own words (build), the same ones.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "spatial/ray_grid.h"

namespace swarmsim {

class LaneIndex {
 public:
  // the word of group GROUP of a cell of COUNT discs: 1 when a further group of the cell
  // holds discs, and, above, 1 << 16 when the cell is near a wall
  static int32_t word(int group, int count, bool nearWall) {
    return ((group + 1) * RayGrid::kLanes < count ? 1 : 0) | (nearWall ? 1 << 16 : 0);
  }
  // every group's word of GRID (the index of RayGrid::groups()) into OUT, room for every
  // cell's groups, with the wall flags WALLCELLS (one byte per cell; nullptr: every cell near)
  static void build(const RayGrid& grid, const uint8_t* wallCells, int32_t* out);

  // the words of GRID as it is now, with WALLCELLS (which must outlive the index): from the
  // cells listed since the last follow() of the same grid, flags and epoch, else all of them.
  // GRID must not change while a cast reads the words (follow between a step's phases)
  void follow(const RayGrid& grid, const uint8_t* wallCells);
  // whether words() are GRID's as it is now, with WALLCELLS
  bool current(const RayGrid& grid, const uint8_t* wallCells) const {
    return built_ && grid_ == &grid && wallCells_ == wallCells && epoch_ == grid.epoch() &&
           seen_ == grid.groupChanges().size();
  }
  const int32_t* words() const { return words_.data(); }
  // how many cells of the grid the words are of hold discs in more than one group (the lane
  // walk's choice of groups a step)
  int multiGroupCells() const { return multiGroupCells_; }
  // the same of GRID as it is now, counted
  static int multiGroupCellsOf(const RayGrid& grid);

 private:
  // cell C's words, from GRID's count
  void update(const RayGrid& grid, int c);

  const RayGrid* grid_ = nullptr;
  const uint8_t* wallCells_ = nullptr;
  bool built_ = false;
  uint64_t epoch_ = 0;  // the grid's epoch the words are of
  size_t seen_ = 0;     // how many of that epoch's groupChanges() they include
  int multiGroupCells_ = 0;
  std::vector<int32_t> words_;
};

}  // namespace swarmsim
