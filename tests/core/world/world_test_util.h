// world_test_util.h — small worlds for engine tests.
#pragma once

#include <vector>

#include "swarmsim/world_params.h"
#include "arena/arena.h"

namespace swarmsim::test {

// a SIZE x SIZE arena with a wall border of BORDER px
inline Arena walledSquare(int size, int border) {
  std::vector<uint8_t> walls(static_cast<size_t>(size) * size, 0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      if (x < border || y < border || x >= size - border || y >= size - border)
        walls[static_cast<size_t>(y) * size + x] = 1;
  return Arena::fromWalls(size, size, std::move(walls));
}

inline WorldParams smallParams(int size, int robots, int tokensPerType) {
  WorldParams p;
  p.width = p.height = size;
  p.robotCount = robots;
  p.tokenCount = tokensPerType;
  p.rays = {{0, -8, 0}, {0, 8, 0}, {0, 0, 90}, {0, 0, -90}};
  p.seed = 11;
  return p;
}

}  // namespace swarmsim::test
