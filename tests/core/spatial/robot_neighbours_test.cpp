// robot_neighbours_test.cpp — the neighbour query gives brute force's set, ascending, for a
// small swarm (pairwise rows) and a large one (cells), as positions and radii change; every
// robot's lists at once give the same lists.
#include "spatial/robot_neighbours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

std::vector<int> bruteForce(const std::vector<float>& x, const std::vector<float>& y, int robot,
                            float radius) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(x.size()); ++j) {
    const float dx = x[j] - x[robot], dy = y[j] - y[robot];
    if (j != robot && dx * dx + dy * dy <= radius * radius) out.push_back(j);
  }
  return out;
}

TEST(RobotNeighbours, TheSetsOfBruteForceSmallAndLargeSwarms) {
  for (int count : {100, 300}) {
    Rng draw(static_cast<uint64_t>(count));
    RobotNeighbours neighbours(1024, 1024, 16);
    std::vector<float> x(static_cast<size_t>(count)), y(static_cast<size_t>(count));
    std::vector<int> got;
    for (int64_t stamp = 0; stamp < 6; ++stamp) {
      // new positions each stamp (some on one spot, so distances of 0 come up)
      for (int i = 0; i < count; ++i) {
        x[static_cast<size_t>(i)] = static_cast<float>(draw.uniform() * 1024);
        y[static_cast<size_t>(i)] =
            i % 17 == 0 ? 512.0f : static_cast<float>(draw.uniform() * 1024);
      }
      for (float radius : {48.0f, 150.0f}) {
        for (int robot = 0; robot < count; robot += 7) {
          neighbours.query(x.data(), y.data(), count, stamp, robot, radius, got);
          ASSERT_EQ(got, bruteForce(x, y, robot, radius))
              << count << " robots, stamp " << stamp << ", radius " << radius << ", robot "
              << robot;
        }
      }
    }
  }
}

TEST(RobotNeighbours, TheSetsOfBruteForceInALargeSwarmWithACrowd) {
  // 2,000 robots in a 4096 px square, a fifth of them crowded into 200 px (a query there finds
  // hundreds, sorted another way than a street's few); cells of one radius, then another
  const int count = 2000;
  Rng draw(7);
  RobotNeighbours neighbours(4096, 4096, 16);
  std::vector<float> x(static_cast<size_t>(count)), y(static_cast<size_t>(count));
  std::vector<int> got;
  for (int64_t stamp = 0; stamp < 3; ++stamp) {
    for (int i = 0; i < count; ++i) {
      const bool crowd = i % 5 == 0;
      const double side = crowd ? 200 : 4096, offset = crowd ? 1900 : 0;
      x[static_cast<size_t>(i)] = static_cast<float>(offset + draw.uniform() * side);
      y[static_cast<size_t>(i)] = static_cast<float>(offset + draw.uniform() * side);
    }
    for (float radius : {128.0f, 300.0f}) {
      size_t most = 0;
      for (int robot = 0; robot < count; robot += 3) {
        neighbours.query(x.data(), y.data(), count, stamp, robot, radius, got);
        ASSERT_EQ(got, bruteForce(x, y, robot, radius))
            << "stamp " << stamp << ", radius " << radius << ", robot " << robot;
        most = std::max(most, got.size());
      }
      // (the crowd's queries took the sort: 400 robots in 200 x 200 px)
      EXPECT_GT(most, 300u);
    }
  }
}

// every robot's lists at once: each robot's list brute force's (a large swarm's written by
// symmetry, not sorted: the crowd's lists are long); asked again for the same positions and
// radius, the same lists without a rebuild; a query between for another radius changes nothing
TEST(RobotNeighbours, EveryRobotsListsAtOnceAreTheQueries) {
  for (int count : {100, 256, 257, 2000}) {
    Rng draw(static_cast<uint64_t>(count) + 3);
    const float side = count <= 256 ? 1024 : 4096;
    RobotNeighbours neighbours(side, side, 16);
    std::vector<float> x(static_cast<size_t>(count)), y(static_cast<size_t>(count));
    NeighbourListStore store;
    std::vector<int> got;
    for (int64_t stamp = 0; stamp < 3; ++stamp) {
      // (a tenth of the robots crowded into 100 x 100 px, some on one spot)
      for (int i = 0; i < count; ++i) {
        const bool crowd = i % 10 == 0;
        const float offset = crowd ? side / 2 : 0, extent = crowd ? 100 : side;
        x[static_cast<size_t>(i)] = offset + static_cast<float>(draw.uniform() * extent);
        y[static_cast<size_t>(i)] =
            i % 13 == 0 ? side / 3 : offset + static_cast<float>(draw.uniform() * extent);
      }
      for (float radius : {128.0f, 300.0f}) {
        neighbours.query(x.data(), y.data(), count, stamp, 0, radius / 2, got);
        neighbours.lists(x.data(), y.data(), count, stamp, radius, store);
        const NeighbourLists lists = store.view();
        ASSERT_EQ(lists.start.size(), static_cast<size_t>(count) + 1);
        for (int robot = 0; robot < count; ++robot) {
          const std::span<const int32_t> of = lists.of(robot);
          ASSERT_EQ(std::vector<int>(of.begin(), of.end()), bruteForce(x, y, robot, radius))
              << count << " robots, stamp " << stamp << ", radius " << radius << ", robot "
              << robot;
        }
        EXPECT_EQ(lists.ids.size(), static_cast<size_t>(lists.start.back()));
        const std::vector<int32_t> ids(lists.ids.begin(), lists.ids.end());
        neighbours.query(x.data(), y.data(), count, stamp, 1, radius / 3, got);
        neighbours.lists(x.data(), y.data(), count, stamp, radius, store);
        EXPECT_EQ(std::vector<int32_t>(store.view().ids.begin(), store.view().ids.end()), ids);
      }
    }
  }
}

}  // namespace
}  // namespace swarmsim
