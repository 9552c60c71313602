// cell_order_test.cpp — CellOrder: the ranks of cells in strips, worked by hand, and its
// counting sort held to a stable sort by rank.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "spatial/cell_order.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

TEST(CellOrder, RanksCellsInStripsOfFourRowsColumnByColumn) {
  // 640 x 640 px in cells of 64: 10 x 10 cells, strips of 4 rows, 40 ranks a strip
  const CellOrder order(CellLayout(640, 640, 64));
  EXPECT_EQ(order.rankOf(10, 10), 0);     // cell (0, 0)
  EXPECT_EQ(order.rankOf(10, 200), 3);    // (0, 3): the strip's first column, its last row
  EXPECT_EQ(order.rankOf(70, 10), 4);     // (1, 0): the next column
  EXPECT_EQ(order.rankOf(639, 255), 39);  // (9, 3): the strip's last cell
  EXPECT_EQ(order.rankOf(10, 260), 40);   // (0, 4): the second strip
  EXPECT_EQ(order.rankOf(200, 300), 40 + 3 * 4 + 0);  // (3, 4)
  // outside the layout: the cell at its edge, (0, 9) and (9, 0); the last strip of 2 rows
  EXPECT_EQ(order.rankOf(-5, 700), 80 + 1);
  EXPECT_EQ(order.rankOf(900, -3), 9 * 4);
}

TEST(CellOrder, SortsAsAStableSortByRank) {
  // random points (some outside the layout, some in one cell) in the order of a stable sort
  // of their indices by rank, for layouts whose rows do and do not fill the last strip
  for (const CellLayout cells : {CellLayout(1024, 1024, 64), CellLayout(700, 333, 64),
                                 CellLayout(64, 64, 64), CellLayout(10240, 512, 64)}) {
    CellOrder order(cells);
    Rng rng(11);
    for (const int n : {0, 1, 7, 300, 2000}) {
      std::vector<float> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
      const float w = static_cast<float>(cells.nx) * cells.size;
      const float h = static_cast<float>(cells.ny) * cells.size;
      for (int i = 0; i < n; ++i) {
        x[static_cast<size_t>(i)] = static_cast<float>(rng.uniform() * 1.2 * w - 0.1 * w);
        y[static_cast<size_t>(i)] = i % 5 == 0 ? 1.0f : static_cast<float>(rng.uniform() * 1.2 * h - 0.1 * h);
      }
      std::vector<int32_t> sorted(static_cast<size_t>(n), -1);
      order.sort(x.data(), y.data(), n, sorted.data());
      std::vector<int32_t> expected(static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) expected[static_cast<size_t>(i)] = i;
      std::stable_sort(expected.begin(), expected.end(), [&](int32_t a, int32_t b) {
        return order.rankOf(x[static_cast<size_t>(a)], y[static_cast<size_t>(a)]) <
               order.rankOf(x[static_cast<size_t>(b)], y[static_cast<size_t>(b)]);
      });
      EXPECT_EQ(sorted, expected) << n << " points in " << cells.nx << " x " << cells.ny;
    }
  }
}

}  // namespace
}  // namespace swarmsim
