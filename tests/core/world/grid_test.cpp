#include "world/grid.h"

#include "world/circle_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace swarmsim {
namespace {

TEST(UniformGrid, InsertRemoveAndContains) {
  UniformGrid grid(100, 40, 1);
  grid.insert(0, 70.5f, 3.5f);
  grid.insert(1, 70.2f, 3.9f);  // the same cell
  grid.insert(2, 5.5f, 39.5f);
  EXPECT_EQ(grid.cell(70, 3).size(), 2u);
  grid.remove(0);
  EXPECT_FALSE(grid.contains(0));
  EXPECT_EQ(grid.cell(70, 3), std::vector<int32_t>{1});
  grid.clear();
  EXPECT_FALSE(grid.contains(2));
  EXPECT_TRUE(grid.cell(5, 39).empty());
}

TEST(UniformGrid, CandidatesCoverEveryItemWithinTheRadius) {
  UniformGrid grid(64, 64, 8);
  const std::vector<float> x = {1, 20, 33, 60, 9}, y = {1, 30, 33, 2, 9};
  grid.rebuild(x.data(), y.data(), 5);
  std::vector<int32_t> seen;
  grid.forEachCandidate(30, 30, 6, [&](int32_t i) { seen.push_back(i); });
  std::sort(seen.begin(), seen.end());
  // the square [24, 36]^2 covers cells 3..4 on each axis: item 2 (33, 33) only; item 1
  // (20, 30) is in cell (2, 3)
  EXPECT_EQ(seen, std::vector<int32_t>{2});
}

// a disc of radius 4 at (30, 31) in 32 px cells overlaps cells x 0..1 and y 0..1
TEST(CircleGrid, ADiscIsInEveryCellItsBoxOverlaps) {
  CircleGrid grid(128, 128, 32, 4);
  grid.insert(7, 30, 31);
  for (int cy = 0; cy < 4; ++cy) {
    for (int cx = 0; cx < 4; ++cx) {
      const bool expected = cx <= 1 && cy <= 1;
      EXPECT_EQ(grid.cell(cx, cy).size(), expected ? 1u : 0u) << cx << "," << cy;
    }
  }
  EXPECT_FLOAT_EQ(grid.cell(1, 1)[0].x, 30);
  EXPECT_EQ(grid.cell(1, 1)[0].id, 7);
  // well inside one cell: only that cell
  grid.insert(8, 80, 80);
  EXPECT_EQ(grid.cell(2, 2).size(), 1u);
  EXPECT_EQ(grid.cell(1, 2).size(), 0u);
  // removal leaves no trace
  grid.remove(7);
  EXPECT_FALSE(grid.contains(7));
  EXPECT_TRUE(grid.cell(0, 0).empty());
  EXPECT_TRUE(grid.cell(1, 1).empty());
}

TEST(CircleGrid, MoveAllFollowsTheDiscs) {
  CircleGrid grid(128, 128, 32, 16);
  std::vector<float> x = {20, 100}, y = {20, 100};
  grid.moveAll(x.data(), y.data(), 2);
  EXPECT_EQ(grid.cell(0, 0).size(), 1u);
  x[0] = 60;  // now spans cells 1..2 in x (44..76)
  grid.moveAll(x.data(), y.data(), 2);
  EXPECT_TRUE(grid.cell(0, 0).empty());
  EXPECT_EQ(grid.cell(1, 0).size(), 1u);
  EXPECT_EQ(grid.cell(2, 0).size(), 1u);
  EXPECT_EQ(grid.cell(3, 3).size(), 1u);  // robot 1 untouched
}

}  // namespace
}  // namespace swarmsim
