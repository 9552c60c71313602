#include "spatial/wall_index.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "wall_cast_util.h"
#include "arena/arena.h"

namespace swarmsim {
namespace {

// a W x H arena with a border WALL px thick (0: none, so rays leave the image) and COUNT random
// wall rectangles of 1 to 12 px a side: far more boxes than WallBoxes takes
Arena manyBlocks(int width, int height, int wall, int count, Rng& rng) {
  std::vector<uint8_t> walls(static_cast<size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (x < wall || y < wall || x >= width - wall || y >= height - wall) {
        walls[static_cast<size_t>(y) * width + x] = 1;
      }
    }
  }
  for (int i = 0; i < count; ++i) {
    const int x0 = static_cast<int>(rng.uniform(0, width - 12));
    const int y0 = static_cast<int>(rng.uniform(0, height - 12));
    const int w = 1 + static_cast<int>(rng.uniform(0, 12)),
              h = 1 + static_cast<int>(rng.uniform(0, 12));
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) walls[static_cast<size_t>(y) * width + x] = 1;
  }
  return Arena::fromWalls(width, height, std::move(walls));
}

TEST(WallIndex, TheObstaclesArenaIsIndexedAndAgreesWithTheMarch) {
  const Arena arena = Arena::load(
      std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data" / "arena_obstacles.png", 1024, 1024);
  // (127 boxes: more than WallBoxes tests one by one)
  EXPECT_GT(arena.wallIndex().boxCount(), WallBoxes::kMaxBoxes);
  EXPECT_GE(arena.wallIndex().listedCount(), arena.wallIndex().boxCount());
  ASSERT_FALSE(arena.wallBoxes().usable());
  expectSameAsMarch(arena, arena.wallIndex(), 5, 20000);
}

TEST(WallIndex, ManyRandomBlocksAgreeWithTheMarch) {
  // every other one without a border: rays leave the image and meet the outside's boxes
  Rng rng(17);
  for (int world = 0; world < 6; ++world) {
    const Arena arena = manyBlocks(300, 260, world % 2 == 0 ? 4 : 0, 120, rng);
    ASSERT_FALSE(arena.wallBoxes().usable());
    expectSameAsMarch(arena, arena.wallIndex(), 300 + static_cast<uint64_t>(world), 20000);
  }
}

TEST(WallIndex, HandWorkedRays) {
  // a row of one-pixel walls at y = 100, x = 0, 2, 4, ..., 98 (50 boxes), no border
  std::vector<uint8_t> walls(200 * 200, 0);
  for (int x = 0; x < 100; x += 2) walls[100 * 200 + x] = 1;
  const Arena arena = Arena::fromWalls(200, 200, std::move(walls));
  const WallIndex& index = arena.wallIndex();
  ASSERT_TRUE(index.usable());
  EXPECT_EQ(index.boxCount(), 50);
  // down from (10.5, 50.5): the pixel square [10, 11) x [100, 101) at t = 49.5
  EXPECT_EQ(index.cast(10.5f, 50.5f, 0, 1, 100), 49.5f);
  // the same within a limit short of it: none
  EXPECT_LT(index.cast(10.5f, 50.5f, 0, 1, 49), 0);
  // down between two of them (x = 11.5, a gap): through, to the image's bottom edge, y = 200
  EXPECT_EQ(index.cast(11.5f, 50.5f, 0, 1, 1000), 149.5f);
  // along the row from the right: the last wall pixel's right edge, x = 99, at t = 150.5 - 99
  EXPECT_EQ(index.cast(150.5f, 100.5f, -1, 0, 1000), 51.5f);
  // from outside the image: 0
  EXPECT_EQ(index.cast(-1, 50, 1, 0, 100), 0);
}

}  // namespace
}  // namespace swarmsim
