// lane_index_test.cpp — the lane walk's words: worked by hand for a few cells, and a followed
// index equal to one built from scratch through growth, removals and moves.
#include "sense/lane_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

TEST(LaneIndex, AWordSaysAFurtherGroupHoldsDiscsAndTheCellIsNearAWall) {
  // groups of four: of a cell of 5 discs, group 0 has a further one, group 1 not
  EXPECT_EQ(LaneIndex::word(0, 5, false), 1);
  EXPECT_EQ(LaneIndex::word(1, 5, false), 0);
  EXPECT_EQ(LaneIndex::word(0, 4, false), 0);
  EXPECT_EQ(LaneIndex::word(0, 0, true), 1 << 16);
  EXPECT_EQ(LaneIndex::word(1, 9, true), (1 << 16) | 1);
  EXPECT_EQ(LaneIndex::word(2, 9, true), 1 << 16);
}

TEST(LaneIndex, BuildsEveryCellsWordsWithTheWallFlags) {
  // 2 x 1 cells of 64 px, two groups each: cell 0 holds 6 tokens, cell 1 one; cell 1 near a wall
  RayGrid grid(128, 64, 64);
  for (int t = 0; t < 6; ++t) grid.insert(RayGrid::tokenKey(t), static_cast<float>(8 + 8 * t), 20, 4);
  grid.insert(RayGrid::tokenKey(6), 100, 20, 4);
  ASSERT_EQ(grid.groupsPerCell(), 2);
  const uint8_t near[2] = {0, 1};
  std::vector<int32_t> words(4, -1);
  LaneIndex::build(grid, near, words.data());
  EXPECT_EQ(words, (std::vector<int32_t>{1, 0, 1 << 16, 1 << 16}));
  // without flags every cell is near
  LaneIndex::build(grid, nullptr, words.data());
  EXPECT_EQ(words, (std::vector<int32_t>{(1 << 16) | 1, 1 << 16, 1 << 16, 1 << 16}));
}

TEST(LaneIndex, IsCurrentOnlyForTheGridAndFlagsItFollowedAsTheyAre) {
  RayGrid grid(128, 64, 64), other(128, 64, 64);
  const uint8_t near[2] = {0, 1}, far[2] = {0, 0};
  LaneIndex index;
  EXPECT_FALSE(index.current(grid, near));
  index.follow(grid, near);
  EXPECT_TRUE(index.current(grid, near));
  EXPECT_FALSE(index.current(grid, far));
  EXPECT_FALSE(index.current(other, near));
  // a disc that brings no group into use leaves it current; the fifth of a cell does not
  for (int t = 0; t < 4; ++t) grid.insert(RayGrid::tokenKey(t), static_cast<float>(8 + 8 * t), 20, 4);
  EXPECT_TRUE(index.current(grid, near));
  grid.insert(RayGrid::tokenKey(4), 48, 20, 4);
  EXPECT_FALSE(index.current(grid, near));
  index.follow(grid, near);
  EXPECT_TRUE(index.current(grid, near));
  EXPECT_EQ(index.words()[0], 1);
}

// a followed index equals the words built anew, step after step: tokens coming and going and
// robots moving in cells of CELLSIZE (cells overflowing their capacity: new epochs), the index
// following every STRIDE steps
void expectFollowedEqualsBuilt(float cellSize, int stride) {
  const float size = 200, tokenR = 4, robotR = 16;
  RayGrid grid(size, size, cellSize);
  std::vector<uint8_t> near(static_cast<size_t>(grid.nx() * grid.ny()));
  for (size_t c = 0; c < near.size(); ++c) near[c] = c % 3 == 0 ? 1 : 0;
  Rng rng(21);
  std::map<int32_t, bool> live;
  std::vector<float> robotX(30), robotY(30);
  for (int i = 0; i < 30; ++i) {
    robotX[i] = static_cast<float>(rng.uniform(0, size));
    robotY[i] = static_cast<float>(rng.uniform(0, size));
  }
  grid.moveRobots(robotX.data(), robotY.data(), 30, robotR);
  LaneIndex index;
  const uint64_t firstEpoch = grid.epoch();
  int stale = 0;  // follows that found the words out of date
  int multiSeen = 0;  // the most cells of more than one group at a follow
  for (int step = 0; step < 600; ++step) {
    if (step % stride == 0) {
      stale += index.current(grid, near.data()) ? 0 : 1;
      index.follow(grid, near.data());
      ASSERT_TRUE(index.current(grid, near.data()));
      std::vector<int32_t> built(static_cast<size_t>(grid.nx() * grid.ny() * grid.groupsPerCell()));
      LaneIndex::build(grid, near.data(), built.data());
      for (size_t k = 0; k < built.size(); ++k) {
        ASSERT_EQ(index.words()[k], built[k]) << "step " << step << " word " << k;
      }
      // and the cells of more than one group in use, kept as the words change, counted
      int multi = 0;
      for (int c = 0; c < grid.nx() * grid.ny(); ++c) multi += grid.counts()[c] > 4 ? 1 : 0;
      ASSERT_EQ(index.multiGroupCells(), multi) << "step " << step;
      ASSERT_EQ(LaneIndex::multiGroupCellsOf(grid), multi) << "step " << step;
      multiSeen = std::max(multiSeen, multi);
    }
    // tokens come and go (up to 160), robots move a little or jump
    const int32_t key = RayGrid::tokenKey(static_cast<int32_t>(rng.uniform(0, 160)));
    if (live[key]) {
      grid.remove(key);
      live[key] = false;
    } else {
      grid.insert(key, static_cast<float>(rng.uniform(0, size)),
                  static_cast<float>(rng.uniform(0, size)), tokenR);
      live[key] = true;
    }
    for (int i = 0; i < 30; ++i) {
      const bool jump = rng.uniform() < 0.1;
      robotX[i] = jump ? static_cast<float>(rng.uniform(0, size))
                       : std::clamp(robotX[i] + static_cast<float>(rng.uniform(-3, 3)), 0.0f, size);
      robotY[i] = jump ? static_cast<float>(rng.uniform(0, size))
                       : std::clamp(robotY[i] + static_cast<float>(rng.uniform(-3, 3)), 0.0f, size);
    }
    grid.moveRobots(robotX.data(), robotY.data(), 30, robotR);
  }
  // (the grid did go through new epochs, and the words were out of date at most follows)
  EXPECT_GT(grid.epoch(), firstEpoch);
  EXPECT_GT(stale, 300 / stride);
  // (and cells of more than four discs were counted)
  EXPECT_GT(multiSeen, 0);
}

TEST(LaneIndex, FollowedEqualsBuiltThroughGrowthRemovalsAndMoves) {
  for (const float cellSize : {50.0f, 25.0f}) {
    for (const int stride : {1, 7}) {
      SCOPED_TRACE(::testing::Message() << "cells " << cellSize << " stride " << stride);
      expectFollowedEqualsBuilt(cellSize, stride);
    }
  }
}

}  // namespace
}  // namespace swarmsim
