// wall_cast_util.h — the wall casts of the tests held to the march of the wall bitmap.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "arena/arena.h"

namespace swarmsim {

// WALLS.cast(ox, oy, dx, dy, limit) (WallBoxes or WallIndex, which must be usable) gives the
// march's distance to the bit over RAYS random rays of ARENA: from inside and outside the
// image, a few along the axes and the diagonals, the rest at random angles, random limits
template <class Walls>
void expectSameAsMarch(const Arena& arena, const Walls& walls, uint64_t seed, int rays) {
  ASSERT_TRUE(walls.usable());
  const RayCaster caster(arena, 300);
  Rng rng(seed);
  const double w = arena.width(), h = arena.height();
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const auto ox = static_cast<float>(rng.uniform(-5, w + 5));
    const auto oy = static_cast<float>(rng.uniform(-5, h + 5));
    const double a = rng.uniform(0, 2 * std::numbers::pi);
    const double angle = i % 16 == 0 ? (i / 16 % 8) * std::numbers::pi / 4 : a;
    const auto dx = static_cast<float>(std::cos(angle)), dy = static_cast<float>(std::sin(angle));
    const auto limit = static_cast<float>(rng.uniform(0, 300));
    const float march = caster.marchWalls(ox, oy, dx, dy, limit);
    const float other = walls.cast(ox, oy, dx, dy, limit);
    if (march >= 0) ++hits;
    ASSERT_EQ(march < 0, other < 0)
        << "ray " << i << " from (" << ox << ", " << oy << ") along (" << dx << ", " << dy
        << ") limit " << limit << ": march " << march << ", other " << other;
    if (march >= 0) {
      ASSERT_EQ(march, other) << "ray " << i << " from (" << ox << ", " << oy << ") along (" << dx
                              << ", " << dy << ")";
    }
    // and the caster's own answer is the same
    ASSERT_EQ(caster.castWalls(ox, oy, dx, dy, limit), other);
  }
  // (the rays test something: many of them hit a wall)
  EXPECT_GT(hits, rays / 10);
}

}  // namespace swarmsim
