#include "spatial/ray_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

// the keys held by cell C, and a check that its unused lanes are empty (NaN, no key)
std::set<int32_t> keysOf(const RayGrid& grid, int c) {
  const RayGrid::CellView cell = grid.cell(c);
  std::set<int32_t> keys;
  for (int lane = 0; lane < cell.count; ++lane) keys.insert(cell.key(lane));
  EXPECT_EQ(keys.size(), static_cast<size_t>(cell.count)) << "a key twice in cell " << c;
  for (int lane = cell.count; lane < grid.capacity(); ++lane) {
    EXPECT_TRUE(std::isnan(cell.x(lane)) && std::isnan(cell.y(lane))) << c << ":" << lane;
    EXPECT_EQ(cell.key(lane), RayGrid::kNoKey);
  }
  return keys;
}

TEST(RayGrid, KeysNameKindAndIndex) {
  EXPECT_EQ(RayGrid::rankOf(RayGrid::robotKey(5)), 1);
  EXPECT_EQ(RayGrid::indexOf(RayGrid::robotKey(5)), 5);
  EXPECT_EQ(RayGrid::rankOf(RayGrid::tokenKey(2299)), 2);
  EXPECT_EQ(RayGrid::indexOf(RayGrid::tokenKey(2299)), 2299);
}

TEST(RayGrid, ADiscIsInEveryCellItsBoxOverlapsWithItsRadius) {
  // token of radius 4 at (62, 10) in 64 px cells: cells x 0..1, y 0; robot of radius 16
  // at (100, 100): cell (1, 1) only
  RayGrid grid(256, 256, 64);
  grid.insert(RayGrid::tokenKey(3), 62, 10, 4);
  grid.insert(RayGrid::robotKey(0), 100, 100, 16);
  EXPECT_EQ(keysOf(grid, 0), std::set<int32_t>{RayGrid::tokenKey(3)});
  EXPECT_EQ(keysOf(grid, 1), std::set<int32_t>{RayGrid::tokenKey(3)});
  EXPECT_EQ(keysOf(grid, 4 + 1), std::set<int32_t>{RayGrid::robotKey(0)});
  EXPECT_TRUE(keysOf(grid, 4).empty());
  const RayGrid::CellView cell = grid.cell(5);
  EXPECT_FLOAT_EQ(cell.x(0), 100);
  EXPECT_FLOAT_EQ(cell.y(0), 100);
  EXPECT_FLOAT_EQ(cell.r(0), 16);
  // removal leaves empty lanes behind
  grid.remove(RayGrid::tokenKey(3));
  EXPECT_FALSE(grid.contains(RayGrid::tokenKey(3)));
  EXPECT_TRUE(grid.contains(RayGrid::robotKey(0)));
  EXPECT_TRUE(keysOf(grid, 0).empty());
  EXPECT_TRUE(keysOf(grid, 1).empty());
}

TEST(RayGrid, ListsTheCellsWhoseGroupsInUseChanged) {
  // 4 x 4 cells of 64 px, each first of two groups of four lanes (capacity 8)
  RayGrid grid(256, 256, 64);
  const uint64_t start = grid.epoch();
  EXPECT_TRUE(grid.groupChanges().empty());
  // four tokens in cell 0 fill its first group: no group came into use
  for (int t = 0; t < 4; ++t) grid.insert(RayGrid::tokenKey(t), static_cast<float>(10 + 10 * t), 10, 4);
  EXPECT_TRUE(grid.groupChanges().empty());
  // the fifth starts its second group, its removal ends it; a robot moving inside its cells
  // changes no count
  grid.insert(RayGrid::tokenKey(4), 50, 10, 4);
  EXPECT_EQ(grid.groupChanges(), std::vector<int32_t>{0});
  const float x = 160, y = 160;
  grid.moveRobots(&x, &y, 1, 16);
  const float x2 = 161;
  grid.moveRobots(&x2, &y, 1, 16);
  grid.remove(RayGrid::tokenKey(4));
  EXPECT_EQ(grid.groupChanges(), (std::vector<int32_t>{0, 0}));
  EXPECT_EQ(grid.epoch(), start);
  // the ninth disc of cell 0 is past the capacity: every cell's capacity grows, a new epoch,
  // whose list starts with the ninth's new group (the fifth's came and went in the old one)
  for (int t = 4; t < 9; ++t) grid.insert(RayGrid::tokenKey(t), static_cast<float>(10 + 5 * t), 40, 4);
  EXPECT_EQ(grid.capacity(), 16);
  EXPECT_EQ(grid.epoch(), start + 1);
  EXPECT_EQ(grid.groupChanges(), std::vector<int32_t>{0});
  // a list of one entry per cell (16) is full: the next change starts an epoch instead
  for (int k = 0; k < 15; ++k) {
    if (k % 2 == 0) {
      grid.remove(RayGrid::tokenKey(8));
    } else {
      grid.insert(RayGrid::tokenKey(8), 50, 40, 4);
    }
    EXPECT_EQ(grid.groupChanges().size(), static_cast<size_t>(k + 2)) << k;
  }
  EXPECT_EQ(grid.epoch(), start + 1);
  grid.insert(RayGrid::tokenKey(8), 50, 40, 4);
  EXPECT_TRUE(grid.groupChanges().empty());
  EXPECT_EQ(grid.epoch(), start + 2);
  // and reset() starts one too
  grid.reset(256, 256, 64);
  EXPECT_EQ(grid.epoch(), start + 3);
}

// many discs in few cells of side CELLSIZE (every cell overflows its first capacity several
// times), tokens coming and going and robots moving for 400 steps, then every cell compared
// with a brute-force model
void expectModelThroughGrowthRemovalsAndMoves(float cellSize) {
  const float size = 200, tokenR = 4, robotR = 16;
  RayGrid grid(size, size, cellSize);
  Rng rng(12);
  std::map<int32_t, std::pair<float, float>> live;  // key -> centre
  std::vector<float> robotX(30), robotY(30);
  auto place = [&](float& x, float& y) {
    x = static_cast<float>(rng.uniform(0, size));
    y = static_cast<float>(rng.uniform(0, size));
  };
  for (int i = 0; i < 30; ++i) place(robotX[i], robotY[i]);
  grid.moveRobots(robotX.data(), robotY.data(), 30, robotR);
  // every cell holds exactly the discs whose box overlaps it, at their current centres
  const auto expectModel = [&](int step) {
    std::map<int32_t, std::pair<float, float>> all = live;
    for (int i = 0; i < 30; ++i) all[RayGrid::robotKey(i)] = {robotX[i], robotY[i]};
    for (int cy = 0; cy < grid.ny(); ++cy) {
      for (int cx = 0; cx < grid.nx(); ++cx) {
        std::set<int32_t> expected;
        for (const auto& [key, at] : all) {
          const float r = RayGrid::rankOf(key) == 1 ? robotR : tokenR;
          if (grid.cellX(at.first - r) <= cx && cx <= grid.cellX(at.first + r) &&
              grid.cellY(at.second - r) <= cy && cy <= grid.cellY(at.second + r)) {
            expected.insert(key);
          }
        }
        const int c = cy * grid.nx() + cx;
        ASSERT_EQ(keysOf(grid, c), expected) << "step " << step << ", cell " << cx << "," << cy;
        const RayGrid::CellView cell = grid.cell(c);
        for (int lane = 0; lane < cell.count; ++lane) {
          ASSERT_EQ(cell.x(lane), all[cell.key(lane)].first) << "step " << step;
          ASSERT_EQ(cell.y(lane), all[cell.key(lane)].second) << "step " << step;
        }
      }
    }
  };
  for (int step = 0; step < 400; ++step) {
    // (the cells every tenth step, so that a robot's lanes gone stale show soon)
    if (step % 10 == 0) expectModel(step);
    // tokens come and go
    const int32_t token = static_cast<int32_t>(rng.uniform(0, 120));
    const int32_t key = RayGrid::tokenKey(token);
    if (live.count(key)) {
      grid.remove(key);
      live.erase(key);
    } else {
      float x, y;
      place(x, y);
      grid.insert(key, x, y, tokenR);
      live[key] = {x, y};
    }
    // robots move a little (most stay in their cells) or jump
    for (int i = 0; i < 30; ++i) {
      if (rng.uniform() < 0.1) {
        place(robotX[i], robotY[i]);
      } else {
        robotX[i] = std::clamp(robotX[i] + static_cast<float>(rng.uniform(-2, 2)), 0.0f, size);
        robotY[i] = std::clamp(robotY[i] + static_cast<float>(rng.uniform(-2, 2)), 0.0f, size);
      }
    }
    grid.moveRobots(robotX.data(), robotY.data(), 30, robotR);
  }
  EXPECT_GT(grid.capacity(), 8);
  expectModel(400);
}

TEST(RayGrid, MatchesABruteForceModelThroughGrowthRemovalsAndMoves) {
  // 50 px cells: a robot in one to four cells, its lanes remembered; 12 px cells: a robot in
  // up to 16, more than the lanes remembered (its lanes are searched)
  for (const float cellSize : {50.0f, 12.0f}) {
    SCOPED_TRACE(cellSize);
    expectModelThroughGrowthRemovalsAndMoves(cellSize);
  }
}

TEST(RayGrid, OverlapQueriesMatchBruteForceToTheBit) {
  // robots (radius 16) and tokens (radius 4) at random in 64 px cells
  RayGrid grid(300, 200, 64);
  Rng rng(31);
  std::vector<std::pair<float, float>> robots, tokens;
  for (int i = 0; i < 40; ++i) {
    robots.emplace_back(static_cast<float>(rng.uniform(0, 300)),
                        static_cast<float>(rng.uniform(0, 200)));
    grid.insert(RayGrid::robotKey(i), robots.back().first, robots.back().second, 16);
  }
  for (int i = 0; i < 400; ++i) {
    tokens.emplace_back(static_cast<float>(rng.uniform(0, 300)),
                        static_cast<float>(rng.uniform(0, 200)));
    grid.insert(RayGrid::tokenKey(i), tokens.back().first, tokens.back().second, 4);
  }
  int found = 0;
  for (int q = 0; q < 3000; ++q) {
    const float x = static_cast<float>(rng.uniform(-10, 310)),
                y = static_cast<float>(rng.uniform(-10, 210));
    const float extra = static_cast<float>(rng.uniform(0, 30));
    const int rank = q % 2 == 0 ? kRobotRank : kTokenRank;
    // what the grid reports, once per disc (the distance the same every time)
    std::map<int32_t, float> got;
    grid.forEachOverlapping(x, y, extra, rank, [&](int32_t key, float d2) {
      EXPECT_EQ(RayGrid::rankOf(key), rank);
      if (got.count(key)) {
        EXPECT_EQ(got[key], d2);
      }
      got[key] = d2;
    });
    // and with their centres: the same discs, each at the centre it was inserted at (robots
    // moved below)
    std::map<int32_t, float> withCentres;
    grid.forEachOverlappingDisc(x, y, extra, rank, [&](int32_t key, float d2, float cx, float cy) {
      const auto& at = rank == kRobotRank ? robots : tokens;
      const auto& centre = at[static_cast<size_t>(RayGrid::indexOf(key))];
      EXPECT_EQ(cx, centre.first);
      EXPECT_EQ(cy, centre.second);
      withCentres[key] = d2;
    });
    EXPECT_EQ(withCentres, got);
    // every disc of that rank closer than its radius + extra, with dx * dx + dy * dy
    std::map<int32_t, float> expected;
    const auto& discs = rank == kRobotRank ? robots : tokens;
    const float radius = rank == kRobotRank ? 16.0f : 4.0f;
    for (size_t i = 0; i < discs.size(); ++i) {
      const float dx = discs[i].first - x, dy = discs[i].second - y;
      const float d2 = dx * dx + dy * dy;
      const float reach = radius + extra;
      if (d2 < reach * reach) {
        const auto index = static_cast<int32_t>(i);
        expected[rank == kRobotRank ? RayGrid::robotKey(index) : RayGrid::tokenKey(index)] = d2;
      }
    }
    ASSERT_EQ(got, expected) << "query " << q << " at " << x << "," << y << " extra " << extra;
    found += static_cast<int>(got.size());
    // (the robots moved a little now and then, in place or across cells)
    if (q % 100 == 99) {
      std::vector<float> rx, ry;
      for (auto& robot : robots) {
        robot.first = std::clamp(robot.first + static_cast<float>(rng.uniform(-20, 20)), 0.0f, 300.0f);
        robot.second = std::clamp(robot.second + static_cast<float>(rng.uniform(-20, 20)), 0.0f, 200.0f);
        rx.push_back(robot.first);
        ry.push_back(robot.second);
      }
      grid.moveRobots(rx.data(), ry.data(), static_cast<int>(rx.size()), 16);
    }
  }
  EXPECT_GT(found, 1000);
}

}  // namespace
}  // namespace swarmsim
