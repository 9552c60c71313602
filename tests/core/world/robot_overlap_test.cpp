// robot_overlap_test.cpp — one robot against all others: touching is not overlapping, a robot
// never overlaps itself, and the robots past a whole vector count.
#include "world/robot_overlap.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmsim {
namespace {

TEST(RobotOverlap, TouchingIsNotOverlappingAndSelfDoesNotCount) {
  // radius 16: centres 32 px apart touch (32^2 = 1024 is not below 1024), 31.5 px overlap
  const float minDist2 = 4 * 16.0f * 16.0f;
  std::vector<float> x = {100, 132, 300}, y = {100, 100, 300};
  EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 3, 0, minDist2));
  EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 3, 2, minDist2));
  x[1] = 131.5f;
  EXPECT_TRUE(overlapsAnyRobot(x.data(), y.data(), 3, 0, minDist2));
  EXPECT_TRUE(overlapsAnyRobot(x.data(), y.data(), 3, 1, minDist2));
  EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 3, 2, minDist2));
  // a lone robot
  EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 1, 0, minDist2));
}

TEST(RobotOverlap, EveryRobotOfALongRowCounts) {
  // 37 robots 40 px apart on a row (two whole vectors and five more); one more, 20 px right of
  // and 20 px below the k-th, overlaps it and its right neighbour (dx = dy = 20: 800 < 1024)
  // and nobody further (dx = 60)
  const float minDist2 = 1024;
  std::vector<float> x, y;
  for (int i = 0; i < 37; ++i) {
    x.push_back(40.0f * static_cast<float>(i));
    y.push_back(0);
  }
  for (int i = 0; i < 37; ++i) EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 37, i, minDist2));
  x.push_back(0);
  y.push_back(20);
  for (const int k : {0, 15, 16, 31, 32, 36}) {
    x.back() = x[static_cast<size_t>(k)] + 20;
    EXPECT_TRUE(overlapsAnyRobot(x.data(), y.data(), 38, 37, minDist2)) << k;
    EXPECT_TRUE(overlapsAnyRobot(x.data(), y.data(), 38, k, minDist2)) << k;
    if (k + 1 < 37) {
      EXPECT_TRUE(overlapsAnyRobot(x.data(), y.data(), 38, k + 1, minDist2)) << k;
    }
    if (k + 2 < 37) {
      EXPECT_FALSE(overlapsAnyRobot(x.data(), y.data(), 38, k + 2, minDist2)) << k;
    }
  }
}

}  // namespace
}  // namespace swarmsim
