// ray_scene_util.h — random cluttered worlds for ray caster tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "arena/arena.h"
#include "spatial/ray_grid.h"

namespace swarmsim::testing {

// robots and tokens placed at random on free space, not overlapping one another; owns the
// arrays and grids a RayScene points into
struct RandomWorld {
  std::vector<float> robotX, robotY, tokenX, tokenY;
  std::vector<int32_t> tokenType;
  RayGrid grid;  // robots and tokens, for the caster (and placement)
  float robotRadius = 16, tokenRadius = 4;

  RandomWorld(const Arena& arena, int robots, int tokens, int types, float cellSize,
              uint64_t seed) {
    Rng rng(seed);
    const float w = static_cast<float>(arena.width()), h = static_cast<float>(arena.height());
    grid.reset(w, h, cellSize);
    auto overlaps = [&](float x, float y, float r) {
      for (size_t i = 0; i < robotX.size(); ++i) {
        if (std::hypot(robotX[i] - x, robotY[i] - y) < robotRadius + r) return true;
      }
      bool hit = false;
      grid.forEachOverlapping(x, y, r, kTokenRank, [&](int32_t, float) { hit = true; });
      return hit;
    };
    // robots first, then tokens, each at the first free random spot (bounded tries)
    for (int i = 0; i < robots; ++i) {
      for (int attempt = 0; attempt < 10000; ++attempt) {
        const float x = static_cast<float>(rng.uniform() * w);
        const float y = static_cast<float>(rng.uniform() * h);
        if (arena.clearance(x, y) < robotRadius || overlaps(x, y, robotRadius)) continue;
        robotX.push_back(x);
        robotY.push_back(y);
        break;
      }
    }
    grid.moveRobots(robotX.data(), robotY.data(), static_cast<int>(robotX.size()), robotRadius);
    for (int i = 0; i < tokens; ++i) {
      for (int attempt = 0; attempt < 10000; ++attempt) {
        const float x = static_cast<float>(rng.uniform() * w);
        const float y = static_cast<float>(rng.uniform() * h);
        if (arena.clearance(x, y) < tokenRadius || overlaps(x, y, tokenRadius)) continue;
        const auto index = static_cast<int32_t>(tokenX.size());
        tokenX.push_back(x);
        tokenY.push_back(y);
        tokenType.push_back(index % types);
        grid.insert(RayGrid::tokenKey(index), x, y, tokenRadius);
        break;
      }
    }
  }

  RayScene scene() const {
    RayScene s;
    s.robotX = robotX.data();
    s.robotY = robotY.data();
    s.robotCount = static_cast<int>(robotX.size());
    s.robotRadius = robotRadius;
    s.tokenX = tokenX.data();
    s.tokenY = tokenY.data();
    s.tokenType = tokenType.data();
    s.tokenCount = static_cast<int>(tokenX.size());
    s.tokenRadius = tokenRadius;
    s.grid = &grid;
    return s;
  }
};

}  // namespace swarmsim::testing
