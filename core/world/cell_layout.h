// cell_layout.h — the geometry of a uniform grid: square cells over a width x height area.
#pragma once

#include <algorithm>
#include <cmath>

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

}  // namespace swarmsim
