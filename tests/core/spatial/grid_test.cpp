#include "spatial/grid.h"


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

}  // namespace
}  // namespace swarmsim
