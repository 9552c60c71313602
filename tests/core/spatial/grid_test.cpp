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

TEST(UniformGrid, MoveKeepsAnItemInItsCellOrTakesItToTheNewOne) {
  UniformGrid grid(100, 40, 10);
  grid.move(0, 15.0f, 5.0f);  // not in the grid yet: inserted, cell (1, 0)
  grid.insert(1, 12.0f, 8.0f);
  EXPECT_EQ(grid.cell(1, 0), (std::vector<int32_t>{0, 1}));
  grid.move(0, 19.5f, 0.5f);  // the same cell: left where it is, before item 1
  EXPECT_EQ(grid.cell(1, 0), (std::vector<int32_t>{0, 1}));
  grid.move(0, 20.5f, 0.5f);  // cell (2, 0): out of (1, 0), into it
  EXPECT_EQ(grid.cell(1, 0), std::vector<int32_t>{1});
  EXPECT_EQ(grid.cell(2, 0), std::vector<int32_t>{0});
  // whatever the moves, each item is in the cell of its last centre, once
  std::vector<float> x(20, 50.0f), y(20, 20.0f);
  for (int round = 0; round < 200; ++round) {
    const int i = (round * 7) % 20;
    x[static_cast<size_t>(i)] = static_cast<float>((round * 37) % 100) + 0.5f;
    y[static_cast<size_t>(i)] = static_cast<float>((round * 13) % 40) + 0.25f;
    grid.move(i + 2, x[static_cast<size_t>(i)], y[static_cast<size_t>(i)]);
  }
  for (int i = 0; i < 20; ++i) {
    if (!grid.contains(i + 2)) continue;
    const auto& cell = grid.cell(grid.cellX(x[static_cast<size_t>(i)]),
                                 grid.cellY(y[static_cast<size_t>(i)]));
    EXPECT_EQ(std::count(cell.begin(), cell.end(), i + 2), 1) << "item " << i + 2;
  }
  int listed = 0;
  for (int cy = 0; cy < grid.ny(); ++cy) {
    for (int cx = 0; cx < grid.nx(); ++cx) listed += static_cast<int>(grid.cell(cx, cy).size());
  }
  EXPECT_EQ(listed, 2 + 20);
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
