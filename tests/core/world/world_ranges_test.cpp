// the move and consume phases in ranges of robots (as threads run them): the same world as the
// whole phases, whatever the ranges and the order they come in.
#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include "swarmsim/rng.h"
#include "world/world.h"
#include "world_test_util.h"

namespace swarmsim {
namespace {

// [0, N) cut into CUTS ranges as ThreadPool::parallelFor cuts it, the last range first (a
// thread may take its range before another that started earlier)
std::vector<std::pair<int, int>> rangesLastFirst(int n, int cuts) {
  std::vector<std::pair<int, int>> ranges;
  for (int k = cuts - 1; k >= 0; --k) {
    ranges.emplace_back(static_cast<int>(static_cast<long>(n) * k / cuts),
                        static_cast<int>(static_cast<long>(n) * (k + 1) / cuts));
  }
  return ranges;
}

using Events = std::vector<std::pair<int, int>>;  // (robot, token) per consumption

// ROBOTS driving at random among 2 x TOKENS tokens (back after 3 iterations, often beside a
// robot), in a SIDE px square, for ITERATIONS: one world moved and fed by the whole phases,
// the other in CUTS ranges, last first; the same events and the same state at every step
void expectRangesStepAsTheWhole(int side, int robots, int tokens, int cuts, int iterations) {
  const Arena arena = test::walledSquare(side, 4);
  WorldParams p = test::smallParams(side, robots, tokens);
  p.respawnDelay = 3;
  World whole(p, arena, 21), ranged(p, arena, 21);
  Rng rng(8);
  int64_t consumed = 0;
  for (int it = 0; it < iterations; ++it) {
    std::vector<float> translation, rotation;
    for (int i = 0; i < p.robotCount; ++i) {
      translation.push_back(static_cast<float>(rng.uniform(0.5, 2.0)));
      rotation.push_back(static_cast<float>(rng.uniform(-30.0, 30.0)));
    }
    for (World* w : {&whole, &ranged}) {
      w->robots().translation = translation;
      w->robots().rotation = rotation;
    }
    Events byWhole, byRanges;
    whole.move();
    whole.consume([&](const Consumption& c) { byWhole.emplace_back(c.robot, c.tokenIndex); });
    for (const auto& [b, e] : rangesLastFirst(robots, cuts)) ranged.proposeMoves(b, e);
    ranged.resolveMoves();
    if (ranged.sensesInOrder()) {
      for (const auto& [b, e] : rangesLastFirst(robots, cuts)) ranged.gridFollowsMovesInOrder(b, e);
      ranged.gridFollowsMovesLeft();
    } else {
      ranged.gridFollowsMoves();
    }
    for (const auto& [b, e] : rangesLastFirst(robots, cuts)) ranged.claimTokens(b, e);
    ranged.settleClaims(
        [&](const Consumption& c) { byRanges.emplace_back(c.robot, c.tokenIndex); });
    ASSERT_EQ(byRanges, byWhole) << "iteration " << it;
    consumed += static_cast<int64_t>(byWhole.size());
    for (World* w : {&whole, &ranged}) {
      w->respawn();
      w->advance();
    }
    ASSERT_EQ(ranged.stateHash(), whole.stateHash()) << "iteration " << it;
  }
  EXPECT_GT(consumed, 200);
}

TEST(WorldRanges, ASmallSwarmInRangesStepsAsTheWhole) {
  expectRangesStepAsTheWhole(400, 30, 150, 3, 600);
}

TEST(WorldRanges, ALargeSwarmInRangesStepsAsTheWhole) {
  // 300 robots (over kPairwiseRobots: the close-pair list through cells, the ray grid's robots
  // moved by ranges of the cell order, the near lists' anchors binned, which the settle moves
  // in robot order), in seven ranges and in ranges of one or two robots
  expectRangesStepAsTheWhole(1100, 300, 500, 7, 200);
  expectRangesStepAsTheWhole(1100, 300, 500, 250, 40);
}

TEST(WorldRanges, MoreClaimRangesThanASettleHoldsIsAnInternalError) {
  const Arena arena = test::walledSquare(400, 4);
  const WorldParams p = test::smallParams(400, 10, 20);  // (the world keeps a reference)
  World w(p, arena, 3);
  w.move();
  for (int k = 0; k < World::kClaimRanges; ++k) w.claimTokens(0, 0);
  EXPECT_THROW(w.claimTokens(0, 0), std::logic_error);
}

}  // namespace
}  // namespace swarmsim
