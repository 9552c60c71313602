// wall_index.h — the wall boxes of an arena of many of them, by cell: rays that need no march.
//
// WallBoxes tests a ray against every box, which pays for up to kMaxBoxes of them; an arena
// drawn with discs or a maze cuts into hundreds (the shipped obstacles arena: 127), and its rays
// used to march the wall bitmap pixel by pixel. Here each box is listed in every cell of
// kCellSize px its closed square touches (and the cells one pixel beyond, so that a ray
// stepping past a cell's corner still meets it), and a ray walks the cells it passes through in
// order (Amanatides-Woo, as the disc walks do), testing each cell's boxes with WallBoxes's slab
// test (WallBoxes::nearestEntry, four boxes at a time). It stops in the first cell whose exit lies
// beyond the nearest box entered, or beyond the limit: the nearest box of all, so the distance
// WallBoxes::cast would give with every box, and the march's (the same caveat at exact corner
// touches). The outside of the image is its few boxes of WallBoxes::withOutside, tested by every
// ray.
#pragma once

#include <cstdint>
#include <vector>

#include "spatial/cell_layout.h"
#include "spatial/wall_boxes.h"

namespace swarmsim {

class WallIndex {
 public:
  using Box = WallBoxes::Box;
  static constexpr float kCellSize = 128.0f;

  WallIndex() = default;
  // the walls of a W x H image as WallBoxes::withOutside() gives them (of its bitmap)
  WallIndex(const std::vector<Box>& boxes, int width, int height);

  bool usable() const { return !start_.empty(); }
  // the distance along origin + t * (dx, dy) to the first wall box entered within LIMIT, or a
  // negative number when there is none; 0 from outside the image (as WallBoxes::cast)
  float cast(float ox, float oy, float dx, float dy, float limit) const;
  // boxes inside the image, and the boxes listed over all cells
  int boxCount() const { return boxCount_; }
  int listedCount() const { return listedCount_; }

 private:
  using Group = WallBoxes::Group;
  CellLayout cells_;
  std::vector<Group> outside_;  // the outside's boxes (tested by every ray)
  std::vector<int32_t> start_;  // cell c's boxes: groups_[start_[c] .. start_[c + 1])
  std::vector<Group> groups_;   // four boxes at a time (WallBoxes::nearestEntry)
  int boxCount_ = 0, listedCount_ = 0;
  float width_ = 0, height_ = 0;
};

}  // namespace swarmsim
