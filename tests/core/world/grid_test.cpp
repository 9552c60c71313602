#include "world/grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace swarmsim {
namespace {

// whether bit K of a line's occupancy words is set
bool bitSet(const uint64_t* words, int k) {
  return (words[k / 64] >> (k % 64)) & 1;
}

TEST(UniformGrid, OccupancyBitsFollowInsertAndRemove) {
  // 100 x 40 px in cells of 1 px: 100 columns (two words per row), 40 rows
  UniformGrid grid(100, 40, 1);
  ASSERT_EQ(grid.rowWords(), 2);
  ASSERT_EQ(grid.colWords(), 1);
  grid.insert(0, 70.5f, 3.5f);
  grid.insert(1, 70.2f, 3.9f);  // the same cell
  grid.insert(2, 5.5f, 39.5f);
  EXPECT_TRUE(bitSet(grid.rowBits(3), 70));
  EXPECT_TRUE(bitSet(grid.colBits(70), 3));
  EXPECT_TRUE(bitSet(grid.rowBits(39), 5));
  EXPECT_FALSE(bitSet(grid.rowBits(3), 69));
  // the cell stays occupied until its last item goes
  grid.remove(0);
  EXPECT_TRUE(bitSet(grid.rowBits(3), 70));
  grid.remove(1);
  EXPECT_FALSE(bitSet(grid.rowBits(3), 70));
  EXPECT_FALSE(bitSet(grid.colBits(70), 3));
  EXPECT_TRUE(bitSet(grid.colBits(5), 39));
  // clear empties every bit
  grid.clear();
  EXPECT_FALSE(bitSet(grid.rowBits(39), 5));
  EXPECT_FALSE(grid.contains(2));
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

}  // namespace
}  // namespace swarmsim
