// wall_index.cpp — the wall boxes by cell, and a ray's walk through the cells.
#include "spatial/wall_index.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace swarmsim {
WallIndex::WallIndex(const std::vector<Box>& boxes, int width, int height)
    : cells_(static_cast<float>(width), static_cast<float>(height), kCellSize),
      width_(static_cast<float>(width)),
      height_(static_cast<float>(height)) {
  // the image's boxes and the outside's (these reach beyond the image)
  std::vector<Box> inside, outside;
  for (const Box& b : boxes) {
    const bool out = b.x1 <= 0 || b.y1 <= 0 || b.x0 >= width_ || b.y0 >= height_;
    (out ? outside : inside).push_back(b);
  }
  outside_ = WallBoxes::groupsOf(outside);
  boxCount_ = static_cast<int>(inside.size());
  // each box in the cells its closed square touches, one pixel wider
  std::vector<std::vector<Box>> byCell(static_cast<size_t>(cells_.cells()));
  for (const Box& b : inside) {
    const int x0 = cells_.cellX(b.x0 - 1), x1 = cells_.cellX(b.x1 + 1);
    const int y0 = cells_.cellY(b.y0 - 1), y1 = cells_.cellY(b.y1 + 1);
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        byCell[static_cast<size_t>(cy * cells_.nx + cx)].push_back(b);
  }
  // then, cell by cell, as groups of four
  start_.reserve(byCell.size() + 1);
  for (const std::vector<Box>& listed : byCell) {
    start_.push_back(static_cast<int32_t>(groups_.size()));
    const std::vector<Group> groups = WallBoxes::groupsOf(listed);
    groups_.insert(groups_.end(), groups.begin(), groups.end());
    listedCount_ += static_cast<int>(listed.size());
  }
  start_.push_back(static_cast<int32_t>(groups_.size()));
}

float WallIndex::cast(float ox, float oy, float dx, float dy, float limit) const {
  // outside the image is wall
  if (!(ox >= 0 && oy >= 0 && ox < width_ && oy < height_)) return 0;
  float nearest = WallBoxes::nearestEntry(outside_.data(), outside_.size(), ox, oy, dx, dy);
  // the cells from the origin's, in the order the ray passes through them
  CellWalkStart w = cellWalkStart(cells_, ox, oy, dx, dy);
  for (;;) {
    const size_t c =
        static_cast<size_t>(w.cy) * static_cast<size_t>(cells_.nx) + static_cast<size_t>(w.cx);
    const int32_t first = start_[c], end = start_[c + 1];
    nearest = std::min(
        nearest, WallBoxes::nearestEntry(groups_.data() + first, static_cast<size_t>(end - first),
                                         ox, oy, dx, dy));
    // a box entered no later than this cell's exit cannot be beaten by a later cell's
    const float exit = std::min(w.nextX, w.nextY);
    if (nearest <= exit || exit > limit) break;
    // the next cell, chosen without a branch (which way is a coin flip to the predictor)
    const bool alongX = w.nextX < w.nextY;
    w.nextX += alongX ? w.stepX : 0.0f;
    w.nextY += alongX ? 0.0f : w.stepY;
    w.cx += alongX ? w.sx : 0;
    w.cy += alongX ? 0 : w.sy;
    if (static_cast<unsigned>(w.cx) >= static_cast<unsigned>(cells_.nx) ||
        static_cast<unsigned>(w.cy) >= static_cast<unsigned>(cells_.ny)) {
      break;
    }
  }
  return nearest <= limit ? nearest : -1.0f;
}

}  // namespace swarmsim
