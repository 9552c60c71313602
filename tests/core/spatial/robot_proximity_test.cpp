// robot_proximity_test.cpp — the neighbours within a radius (its edge included) come in
// ascending order, one robot's or every robot's at once; a cell's run keeps its order.
#include "spatial/robot_proximity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

TEST(RobotProximity, NeighboursWithinTheRadiusAscendingEdgeIncluded) {
  // robot 0 at the origin; others at 3-4-5 distances: 5 px (radius 5: on the edge, counted),
  // 5.01 px (not), and a row of 40 robots 1 px apart along x from x = 1 (1..4 px are in)
  std::vector<float> x = {0, 3, 3.01f}, y = {0, 4, 4};
  for (int i = 0; i < 40; ++i) {
    x.push_back(static_cast<float>(i + 1));
    y.push_back(0);
  }
  const int n = static_cast<int>(x.size());
  std::vector<int32_t> out(static_cast<size_t>(n), -7);
  const int found = robotsWithin(x.data(), y.data(), n, 0, 25.0f, out.data());
  ASSERT_EQ(found, 6);
  EXPECT_EQ(std::vector<int32_t>(out.begin(), out.begin() + found),
            (std::vector<int32_t>{1, 3, 4, 5, 6, 7}));
  // robot 20 (x = 18): its row neighbours 14..22 (|dx| <= 4, itself excluded), ascending
  const int around = robotsWithin(x.data(), y.data(), n, 20, 16.0f, out.data());
  EXPECT_EQ(std::vector<int32_t>(out.begin(), out.begin() + around),
            (std::vector<int32_t>{16, 17, 18, 19, 21, 22, 23, 24}));
  // a swarm larger than one batch of vectors (600 robots on a row, 1 px apart)
  std::vector<float> rowX, rowY(600, 0.0f);
  for (int i = 0; i < 600; ++i) rowX.push_back(static_cast<float>(i));
  std::vector<int32_t> rowOut(600);
  const int many = robotsWithin(rowX.data(), rowY.data(), 600, 300, 290.0f * 290.0f, rowOut.data());
  ASSERT_EQ(many, 580);
  EXPECT_EQ(rowOut[0], 10);
  EXPECT_EQ(rowOut[289], 299);
  EXPECT_EQ(rowOut[290], 301);
  EXPECT_EQ(rowOut[579], 590);
  // a lone robot has none
  EXPECT_EQ(robotsWithin(x.data(), y.data(), 1, 0, 100.0f, out.data()), 0);
}

// the rows of every robot at once hold exactly each robot's robotsWithin set: hand-placed
// robots on the radius, then random swarms of 1 to 256 robots (many pairs near the radius,
// some robots on the same spot), rows of one word more than needed
TEST(RobotProximity, AllRowsAtOnceAreEachRobotsNeighbours) {
  // robot 0 at the origin, robot 1 on its radius (3-4-5), robot 2 just beyond, robot 3 on 0
  {
    const std::vector<float> x = {0, 3, 3.01f, 0}, y = {0, 4, 4, 0};
    std::vector<uint64_t> rows(4, ~uint64_t{0});
    robotsWithinAll(x.data(), y.data(), 4, 25.0f, 1, rows.data());
    EXPECT_EQ(rows, (std::vector<uint64_t>{0b1010, 0b1101, 0b0010, 0b0011}));
  }
  Rng draw(77);
  for (int round = 0; round < 60; ++round) {
    const int n = round < 4 ? 1 + round : 1 + static_cast<int>(draw.below(256));
    const int words = (n + 63) / 64 + 1;
    const float side = static_cast<float>(50 + draw.below(900));
    std::vector<float> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      x[i] = static_cast<float>(draw.uniform()) * side;
      y[i] = static_cast<float>(draw.uniform()) * side;
      // every fifth robot placed 128 px from an earlier one, give or take an ulp
      if (i > 0 && i % 5 == 0) {
        const int j = static_cast<int>(draw.below(static_cast<uint64_t>(i)));
        x[i] = std::nextafter(x[j] + 128.0f, draw.below(2) ? 0.0f : 2000.0f);
        y[i] = y[j];
      }
      if (i > 0 && i % 17 == 0) {
        x[i] = x[i - 1];
        y[i] = y[i - 1];
      }
    }
    std::vector<uint64_t> rows(static_cast<size_t>(n) * words, ~uint64_t{0});
    robotsWithinAll(x.data(), y.data(), n, 128.0f * 128.0f, words, rows.data());
    std::vector<int32_t> out(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      const int found = robotsWithin(x.data(), y.data(), n, i, 128.0f * 128.0f, out.data());
      std::vector<int32_t> fromRow;
      for (int w = 0; w < words; ++w) {
        for (int b = 0; b < 64; ++b) {
          if ((rows[static_cast<size_t>(i) * words + w] >> b) & 1u) fromRow.push_back(w * 64 + b);
        }
      }
      ASSERT_EQ(fromRow, std::vector<int32_t>(out.begin(), out.begin() + found))
          << "round " << round << ", " << n << " robots, robot " << i;
    }
  }
}

TEST(RobotProximity, ARunsRobotsWithinComeInRunOrder) {
  // runs of 0 to 40 robots with scrambled ids (one of them the asking robot's), a third on the
  // radius's edge or on the asking robot's spot: the robots within, as one by one finds them
  Rng draw(11);
  const float px = 500, py = 300, radius = 20;
  for (int n = 0; n <= 40; ++n) {
    std::vector<float> x, y;
    std::vector<int32_t> id;
    for (int k = 0; k < n; ++k) {
      const double angle = draw.uniform() * 6.283185307179586;
      const double r = k % 3 == 0 ? radius : k % 7 == 0 ? 0.0 : draw.uniform() * 2 * radius;
      x.push_back(px + static_cast<float>(r * std::cos(angle)));
      y.push_back(py + static_cast<float>(r * std::sin(angle)));
      id.push_back((k * 37 + 5) % 97);
    }
    const int32_t self = n > 3 ? id[3] : -1;
    std::vector<int32_t> expected;
    for (int k = 0; k < n; ++k) {
      const float dx = x[static_cast<size_t>(k)] - px, dy = y[static_cast<size_t>(k)] - py;
      if (dx * dx + dy * dy <= radius * radius && id[static_cast<size_t>(k)] != self) {
        expected.push_back(id[static_cast<size_t>(k)]);
      }
    }
    std::vector<int32_t> got(static_cast<size_t>(n) + 1, -7);
    const int found = robotsInRunWithin(x.data(), y.data(), id.data(), n, px, py,
                                        radius * radius, self, got.data());
    got.resize(static_cast<size_t>(found));
    EXPECT_EQ(got, expected) << n << " robots";
  }
}

}  // namespace
}  // namespace swarmsim
