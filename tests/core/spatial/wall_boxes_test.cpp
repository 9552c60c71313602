#include "spatial/wall_boxes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <tuple>
#include <vector>

#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "wall_cast_util.h"

namespace swarmsim {
namespace {

using Box = WallBoxes::Box;

bool sameBox(const Box& a, const Box& b) {
  return a.x0 == b.x0 && a.x1 == b.x1 && a.y0 == b.y0 && a.y1 == b.y1;
}

std::vector<Box> sorted(std::vector<Box> boxes) {
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
    return std::tie(a.y0, a.x0, a.y1, a.x1) < std::tie(b.y0, b.x0, b.y1, b.x1);
  });
  return boxes;
}

// a W x H bitmap from rows of text, '#' = wall
std::vector<uint8_t> bitmap(const std::vector<const char*>& rows) {
  std::vector<uint8_t> walls;
  for (const char* row : rows) {
    for (const char* c = row; *c != 0; ++c) walls.push_back(*c == '#' ? 1 : 0);
  }
  return walls;
}

// a W x H arena walled by a border WALL px thick, plus the wall rectangles RECTS
Arena borderArena(int width, int height, int wall, const std::vector<Box>& rects = {}) {
  std::vector<uint8_t> walls(static_cast<size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      bool w = x < wall || y < wall || x >= width - wall || y >= height - wall;
      for (const Box& b : rects) {
        w = w || (static_cast<float>(x) >= b.x0 && static_cast<float>(x) < b.x1 &&
                  static_cast<float>(y) >= b.y0 && static_cast<float>(y) < b.y1);
      }
      walls[static_cast<size_t>(y) * width + x] = w ? 1 : 0;
    }
  }
  return Arena::fromWalls(width, height, std::move(walls));
}

// the study's walled square
Arena studySquare() {
  return Arena::load(std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data" / "arena_square.png", 1024,
                     1024);
}

// a 240 x 240 arena with five random wall blocks (so that rays meet faces, edges and
// near-corners), with a 6 px border or none (so that rays leave the image)
Arena randomBlocks(Rng& rng, bool border) {
  std::vector<Box> rects;
  for (int i = 0; i < 5; ++i) {
    const auto x = static_cast<float>(std::floor(rng.uniform(10, 200)));
    const auto y = static_cast<float>(std::floor(rng.uniform(10, 200)));
    rects.push_back({x, x + static_cast<float>(std::floor(rng.uniform(1, 40))), y,
                     y + static_cast<float>(std::floor(rng.uniform(1, 40)))});
  }
  return borderArena(240, 240, border ? 6 : 0, rects);
}

TEST(WallBoxes, RunsOfRowsMergeIntoBoxes) {
  // rows 0-1: one run across x 1..3; rows 1-2: a run at x 5; row 3: two runs
  const std::vector<uint8_t> walls = bitmap({
      ".###..",
      ".###.#",
      ".....#",
      "##.##.",
  });
  const std::vector<Box> boxes = sorted(WallBoxes::decompose(walls, 6, 4));
  const std::vector<Box> expected =
      sorted({{1, 4, 0, 2}, {5, 6, 1, 3}, {0, 2, 3, 4}, {3, 5, 3, 4}});
  ASSERT_EQ(boxes.size(), expected.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(sameBox(boxes[i], expected[i])) << i << ": " << boxes[i].x0 << "," << boxes[i].x1
                                                << "," << boxes[i].y0 << "," << boxes[i].y1;
  }
}

TEST(WallBoxes, TheStudysWalledSquareIsFourBoxes) {
  const Arena arena = studySquare();
  const WallBoxes& boxes = arena.wallBoxes();
  ASSERT_TRUE(boxes.usable());
  // (its edges are all wall, so the outside needs no box)
  EXPECT_EQ(boxes.boxes().size(), 4u);
}

TEST(WallBoxes, TooManyBoxesAreNotUsed) {
  // a checkerboard: one box per wall pixel
  std::vector<uint8_t> walls(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) walls[static_cast<size_t>(y) * 64 + x] = (x + y) % 2 == 0;
  const Arena arena = Arena::fromWalls(64, 64, std::move(walls));
  const WallBoxes& boxes = arena.wallBoxes();
  EXPECT_FALSE(boxes.usable());
  EXPECT_TRUE(boxes.boxes().empty());
}

TEST(WallBoxes, HandWorkedRays) {
  // a 100 x 80 arena with a 10 px border and a block [40, 60) x [30, 50)
  const Arena arena = borderArena(100, 80, 10, {{40, 60, 30, 50}});
  const WallBoxes& boxes = arena.wallBoxes();
  ASSERT_TRUE(boxes.usable());
  // east from (20, 40): the block's west face at x = 40
  EXPECT_FLOAT_EQ(boxes.cast(20, 40, 1, 0, 100), 20);
  // west from (20, 40): the border's inner face at x = 10
  EXPECT_FLOAT_EQ(boxes.cast(20, 40, -1, 0, 100), 10);
  // north from (50, 25): the border at y = 10 is 15 away (y grows downwards, dy < 0)
  EXPECT_FLOAT_EQ(boxes.cast(50, 25, 0, -1, 100), 15);
  // south from (50, 25): the block's top face at y = 30
  EXPECT_FLOAT_EQ(boxes.cast(50, 25, 0, 1, 100), 5);
  // beyond the limit: none
  EXPECT_LT(boxes.cast(20, 40, 1, 0, 19.5f), 0);
  // at the limit exactly: hit
  EXPECT_FLOAT_EQ(boxes.cast(20, 40, 1, 0, 20), 20);
  // from inside a wall: 0; from outside the image: 0
  EXPECT_EQ(boxes.cast(45, 35, 1, 0, 100), 0);
  EXPECT_EQ(boxes.cast(-5, 35, 1, 0, 100), 0);
  // diagonal from (20, 20) along (0.6, 0.8): x = 40 at t = 33.33 (y = 46.67, inside the
  // block's rows) comes after y = 30 at t = 12.5 (x = 27.5, left of the block)
  EXPECT_FLOAT_EQ(boxes.cast(20, 20, 0.6f, 0.8f, 100), (40.0f - 20.0f) / 0.6f);
  // along the block's top edge y = 30 exactly: the row y = 30 is wall, so it is hit at x = 40
  EXPECT_FLOAT_EQ(boxes.cast(20, 30, 1, 0, 100), 20);
  // along y = 50 (the row below the block, free): the border at x = 90
  EXPECT_FLOAT_EQ(boxes.cast(20, 50, 1, 0, 100), 70);
}

// the boxes give the lattice's clearance to the bit, over many random points (some on the
// lattice, some in walls, some outside the image)
void expectSameClearance(const Arena& arena, uint64_t seed, int points) {
  ASSERT_TRUE(arena.wallBoxes().usable());
  Rng rng(seed);
  const double w = arena.width(), h = arena.height();
  int positive = 0;
  for (int i = 0; i < points; ++i) {
    auto x = static_cast<float>(rng.uniform(-2, w + 2));
    auto y = static_cast<float>(rng.uniform(-2, h + 2));
    if (i % 8 == 0) {
      x = 0.5f * std::round(2 * x);
      y = 0.5f * std::round(2 * y);
    }
    const float field = arena.latticeClearance(x, y);
    if (field > 0) ++positive;
    ASSERT_EQ(arena.clearance(x, y), field) << "at (" << x << ", " << y << ")";
  }
  EXPECT_GT(positive, points / 2);
}

TEST(WallBoxes, ClearanceIsTheLatticesInTheStudysSquare) {
  const Arena arena = studySquare();
  expectSameClearance(arena, 3, 200000);
}

TEST(WallBoxes, ClearanceIsTheLatticesAmongRandomBlocks) {
  Rng rng(11);
  for (int world = 0; world < 6; ++world) {
    expectSameClearance(randomBlocks(rng, world % 2 == 0), 200 + static_cast<uint64_t>(world),
                        50000);
  }
}

// the per-pixel steps and the block maps an arena of boxes derives from them are the ones the
// lattice gives, entry for entry
void expectSameMapsAsTheLattice(const Arena& arena) {
  ASSERT_TRUE(arena.wallBoxes().usable());
  const Arena lattice =
      Arena::fromWalls(arena.width(), arena.height(), arena.walls(), Arena::FieldSource::Lattice);
  const size_t pixels = static_cast<size_t>(arena.width()) * static_cast<size_t>(arena.height());
  EXPECT_TRUE(std::equal(arena.stepMap(), arena.stepMap() + pixels, lattice.stepMap()));
  const int blocksY = (arena.height() + Arena::kBlockSize - 1) >> Arena::kBlockShift;
  const size_t blocks = static_cast<size_t>(arena.blocksX()) * static_cast<size_t>(blocksY);
  EXPECT_TRUE(
      std::equal(arena.blockStepMap(), arena.blockStepMap() + blocks, lattice.blockStepMap()));
  for (size_t b = 0; b < blocks; ++b) {
    ASSERT_EQ(arena.blockClearanceMap()[b], lattice.blockClearanceMap()[b]) << "block " << b;
  }
}

TEST(WallBoxes, TheMapsAreTheLatticesInTheStudysSquare) {
  expectSameMapsAsTheLattice(studySquare());
}

TEST(WallBoxes, TheMapsAreTheLatticesAmongRandomBlocks) {
  Rng rng(13);
  for (int world = 0; world < 6; ++world)
    expectSameMapsAsTheLattice(randomBlocks(rng, world % 2 == 0));
}

TEST(WallBoxes, LeastFieldOverARangeHandWorked) {
  // one wall pixel square [10, 11) x [20, 21) in a 40 x 40 image with a wall border 1 px thick;
  // in lattice units (half pixels) the square is [20, 22] x [40, 42]
  const Arena arena = borderArena(40, 40, 1, {{10, 11, 20, 21}});
  const WallBoxes& boxes = arena.wallBoxes();
  ASSERT_TRUE(boxes.usable());
  // the range [26, 30] x [44, 50]: nearest point (26, 44), gaps 4 and 2 -> sqrt(20) / 2 px;
  // the border is farther (its inner edge at lattice 2 and 78)
  EXPECT_FLOAT_EQ(boxes.leastField(26, 30, 44, 50), static_cast<float>(std::sqrt(20.0) * 0.5));
  EXPECT_EQ(boxes.leastField(26, 30, 44, 50), boxes.field(26, 44));
  // a range touching the square: 0
  EXPECT_EQ(boxes.leastField(22, 30, 30, 40), 0.0f);
  // a range near the left border only: nearest to the border's inner edge at a = 2, 3 units
  EXPECT_EQ(boxes.leastField(5, 8, 60, 62), 1.5f);
}

TEST(WallBoxes, AgreeWithTheMarchInTheStudysSquare) {
  const Arena arena = studySquare();
  expectSameAsMarch(arena, arena.wallBoxes(), 1, 20000);
}

TEST(WallBoxes, AgreeWithTheMarchAmongRandomBlocks) {
  // every other one without a border (the outside's boxes)
  Rng rng(7);
  for (int world = 0; world < 6; ++world) {
    const Arena arena = randomBlocks(rng, world % 2 == 0);
    const WallBoxes& boxes = arena.wallBoxes();
    ASSERT_TRUE(boxes.usable());
    const bool outside = std::any_of(boxes.boxes().begin(), boxes.boxes().end(),
                                     [](const Box& b) { return b.x0 < 0; });
    EXPECT_EQ(outside, world % 2 == 1);
    expectSameAsMarch(arena, boxes, 100 + static_cast<uint64_t>(world), 20000);
  }
}

}  // namespace
}  // namespace swarmsim
