// cell_layout.h — the geometry of a uniform grid: square cells over a width x height area.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmsim {

struct CellLayout {
  float size = 1;     // px per cell side
  float inverse = 1;  // 1 / size
  int nx = 1, ny = 1;

  CellLayout() = default;
  CellLayout(float width, float height, float cellSize)
      : size(cellSize),
        inverse(1.0f / cellSize),
        nx(std::max(1, static_cast<int>(std::ceil(width / cellSize)))),
        ny(std::max(1, static_cast<int>(std::ceil(height / cellSize)))) {}

  int cells() const { return nx * ny; }
  // the column and the row holding x and y, clamped to the grid
  int cellX(float x) const { return std::clamp(static_cast<int>(x * inverse), 0, nx - 1); }
  int cellY(float y) const { return std::clamp(static_cast<int>(y * inverse), 0, ny - 1); }
};

// where a ray's walk through the cells starts (Amanatides-Woo): the cell holding the origin,
// the step signs, the ray parameters of the first x and y cell borders and the steps between
// borders (+inf along an axis not moved on). The ray casters' walks over discs and over wall
// boxes both start here.
struct CellWalkStart {
  int cx, cy, sx, sy;
  float nextX, nextY, stepX, stepY;
};

inline CellWalkStart cellWalkStart(const CellLayout& cells, float ox, float oy, float dx,
                                   float dy) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const float cell = cells.size;
  CellWalkStart w;
  w.cx = cells.cellX(ox);
  w.cy = cells.cellY(oy);
  // (the signs as arithmetic and the zero cases as selects: which way a ray goes is a coin
  // flip to the branch predictor)
  const int ahead = static_cast<int>(dx > 0), below = static_cast<int>(dy > 0);
  w.sx = 2 * ahead - 1;
  w.sy = 2 * below - 1;
  const float crossX = (static_cast<float>(w.cx + ahead) * cell - ox) / dx;
  const float crossY = (static_cast<float>(w.cy + below) * cell - oy) / dy;
  w.nextX = dx == 0 ? kInf : crossX;
  w.nextY = dy == 0 ? kInf : crossY;
  const float spanX = cell / std::abs(dx), spanY = cell / std::abs(dy);
  w.stepX = dx == 0 ? kInf : spanX;
  w.stepY = dy == 0 ? kInf : spanY;
  return w;
}

}  // namespace swarmsim
