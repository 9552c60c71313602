// the engine's phases: placement, motion and collisions, consumption, respawn, seasons.
#include "world/world.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "sense/ray_caster.h"
#include "swarmsim/config.h"
#include "swarmsim/rng.h"
#include "world_test_util.h"

namespace swarmsim {
namespace {

float distance(float ax, float ay, float bx, float by) {
  return std::hypot(ax - bx, ay - by);
}

// no two robots overlap and no robot touches a wall
void expectNoOverlap(const World& w) {
  const auto& r = w.robots();
  const float R = w.params().robotRadius;
  for (int i = 0; i < w.params().robotCount; ++i) {
    ASSERT_GE(w.arena().clearance(r.x[i], r.y[i]), R) << "robot " << i << " in a wall";
    for (int j = i + 1; j < w.params().robotCount; ++j) {
      ASSERT_GE(distance(r.x[i], r.y[i], r.x[j], r.y[j]), 2 * R - 1e-3f)
          << "robots " << i << " and " << j << " overlap at iteration " << w.iteration();
    }
  }
}

TEST(World, PlacementIsFreeAndDeterministic) {
  const Arena arena = Arena::load(SWARMSIM_SOURCE_DIR "/data/arena_obstacles.png", 1024, 1024);
  WorldParams p = test::smallParams(1024, 100, 300);
  World a(p, arena, 5), b(p, arena, 5), c(p, arena, 6);
  expectNoOverlap(a);
  EXPECT_EQ(a.stateHash(), b.stateHash());
  EXPECT_NE(a.stateHash(), c.stateHash());
  // tokens: on free space, not overlapping each other nor any robot
  const auto& t = a.tokens();
  for (size_t k = 0; k < t.x.size(); ++k) {
    ASSERT_TRUE(t.alive[k]);
    ASSERT_GE(arena.clearance(t.x[k], t.y[k]), p.tokenRadius);
    for (int i = 0; i < p.robotCount; ++i) {
      ASSERT_GE(distance(t.x[k], t.y[k], a.robots().x[i], a.robots().y[i]),
                p.robotRadius + p.tokenRadius);
    }
    for (size_t j = k + 1; j < t.x.size(); ++j) {
      ASSERT_GE(distance(t.x[k], t.y[k], t.x[j], t.y[j]), 2 * p.tokenRadius)
          << "tokens " << k << " and " << j << " overlap";
    }
  }
  EXPECT_EQ(a.liveTokens(0), 300);
  EXPECT_EQ(a.liveTokens(1), 300);
}

TEST(World, SensedRaysFollowTheLayoutGeometryAndMatchTheExactReference) {
  // the study's world and MODEL.md §3.3's layout, robots at random headings; each reading against
  // the exact reference cast from the ray geometry worked out here in double precision:
  // origin = centre + forward * (cos h, sin h) + lateral * (-sin h, cos h), direction h + angle
  const Arena arena = Arena::load(SWARMSIM_SOURCE_DIR "/data/arena_square.png", 1024, 1024);
  WorldParams p = test::smallParams(1024, 100, 1150);
  p.rays = parseSensorLayout(kDefaultSensorLayout);
  p.sensorRange = 196;
  World w(p, arena, 3);
  Rng headings(17);
  for (float& h : w.robots().headingDeg) h = static_cast<float>(headings.uniform(0.0, 360.0));
  w.headingsEdited();
  w.sense(0, p.robotCount);
  const RayScene scene = w.rayScene();
  const size_t rays = p.rays.size();
  int discs = 0, walls = 0;
  for (int i = 0; i < p.robotCount; ++i) {
    const double h = w.robots().headingDeg[i] * M_PI / 180.0;
    for (size_t k = 0; k < rays; ++k) {
      const RaySpec& ray = p.rays[k];
      const double ox = w.robots().x[i] + ray.forward * std::cos(h) - ray.lateral * std::sin(h);
      const double oy = w.robots().y[i] + ray.forward * std::sin(h) + ray.lateral * std::cos(h);
      const double a = h + ray.angleDeg * M_PI / 180.0;
      const RayHit ref = castReference(arena, scene, static_cast<float>(ox), static_cast<float>(oy),
                                       static_cast<float>(std::cos(a)),
                                       static_cast<float>(std::sin(a)), p.sensorRange, i);
      const RayHit& got = w.robots().hits[static_cast<size_t>(i) * rays + k];
      ASSERT_EQ(got.kind, ref.kind) << "robot " << i << " ray " << k;
      ASSERT_EQ(got.index, ref.index) << "robot " << i << " ray " << k;
      ASSERT_EQ(got.type, ref.type) << "robot " << i << " ray " << k;
      ASSERT_NEAR(got.distance, ref.distance, 0.01) << "robot " << i << " ray " << k;
      discs += ref.kind == HitKind::Robot || ref.kind == HitKind::Token;
      walls += ref.kind == HitKind::Wall;
    }
  }
  // (the world is dense enough that most rays meet a token, and some meet walls)
  EXPECT_GT(discs, 400);
  EXPECT_GT(walls, 10);
}

TEST(World, TooFullArenaIsAClearError) {
  const Arena arena = test::walledSquare(128, 4);
  WorldParams p = test::smallParams(128, 40, 0);
  try {
    World w(p, arena, 1);
    FAIL() << "40 robots of 32 px cannot fit in 120x120 px";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("too full"), std::string::npos) << e.what();
  }
}

TEST(World, RobotsNeverOverlapAfter10000RandomSteps) {
  const Arena arena = Arena::load(SWARMSIM_SOURCE_DIR "/data/arena_obstacles.png", 1024, 1024);
  WorldParams p = test::smallParams(1024, 100, 0);
  World w(p, arena, 3);
  Rng rng(99);
  auto& r = w.robots();
  for (int it = 0; it < 10000; ++it) {
    // random actuators at the speed limits, heading into walls and each other
    for (int i = 0; i < p.robotCount; ++i) {
      r.translation[i] = static_cast<float>(rng.uniform(-2.0, 2.0));
      r.rotation[i] = static_cast<float>(rng.uniform(-30.0, 30.0));
    }
    w.move();
    w.advance();
    if (it % 500 == 0 || it == 9999) expectNoOverlap(w);
  }
}

// ROBOTS robots in a walled SIDE px square (world seed SEED) moved STEPS steps through the
// close-pair list and through the grid (one world, two overlap paths), driven by the same
// random speeds (seed DRIVE): the same state after every step, no overlap at the end, and more
// than STEPS robots left where they were by a step (stopped by others or walls)
void expectCloseListMovesAsTheGrid(int side, int robots, uint64_t seed, uint64_t drive, int steps) {
  const Arena arena = test::walledSquare(side, 4);
  WorldParams p = test::smallParams(side, robots, 0);
  World pairwise(p, arena, seed), grid(p, arena, seed);
  grid.setPairwiseOverlapRobots(0);
  Rng rng(drive);
  int blocked = 0;
  for (int it = 0; it < steps; ++it) {
    for (int i = 0; i < robots; ++i) {
      const float v = static_cast<float>(rng.uniform(-2.0, 2.0));
      const float w = static_cast<float>(rng.uniform(-30.0, 30.0));
      pairwise.robots().translation[i] = grid.robots().translation[i] = v;
      pairwise.robots().rotation[i] = grid.robots().rotation[i] = w;
    }
    const std::vector<float> before = pairwise.robots().x;
    pairwise.move();
    grid.move();
    for (int i = 0; i < robots; ++i) blocked += pairwise.robots().x[i] == before[i] ? 1 : 0;
    ASSERT_EQ(pairwise.stateHash(), grid.stateHash()) << "iteration " << it;
    pairwise.advance();
    grid.advance();
  }
  expectNoOverlap(pairwise);
  EXPECT_GT(blocked, steps);
}

TEST(World, PairwiseAndGridOverlapTestsMoveTheSame) {
  // the same crowded world moved with robot-against-robot tests and with the grid (reverts
  // included: 40 robots in a 400 px box collide all the time)
  expectCloseListMovesAsTheGrid(400, 40, 4, 17, 1500);
}

TEST(World, ALargeSwarmsCloseListAndTheGridMoveTheSame) {
  // 400 robots (over kPairwiseRobots: the close-pair list made through cells) crowded into a
  // 1000 px box
  expectCloseListMovesAsTheGrid(1000, 400, 6, 23, 300);
}

// ROBOTS driving at random through 2 x TOKENS tokens in a SIDE px square, the tokens back
// after 3 iterations (so they often reappear next to robots, onto their near lists), for
// ITERATIONS: every step's consumptions are exactly the brute-force ones, each live token
// overlapped by a body going to the nearest robot (ties: the lowest index), whether the robot
// tested its near list or made a new one; returns how many tokens were consumed
int64_t consumeAgainstBruteForce(int side, int robots, int tokens, int iterations) {
  const Arena arena = test::walledSquare(side, 4);
  WorldParams p = test::smallParams(side, robots, tokens);
  p.respawnDelay = 3;
  World w(p, arena, 21);
  Rng rng(8);
  auto& r = w.robots();
  const float reach = p.tokenRadius + p.robotRadius;
  int64_t consumed = 0;
  for (int it = 0; it < iterations; ++it) {
    for (int i = 0; i < p.robotCount; ++i) {
      r.translation[i] = static_cast<float>(rng.uniform(0.5, 2.0));
      r.rotation[i] = static_cast<float>(rng.uniform(-30.0, 30.0));
    }
    w.move();
    // the expected events: robot order, then token order
    std::vector<std::pair<int, int>> expected;
    const TokenArrays& all = w.tokens();
    for (int t = 0; t < static_cast<int>(all.x.size()); ++t) {
      if (!all.alive[t]) continue;
      int best = -1;
      float bestD2 = 0;
      for (int i = 0; i < p.robotCount; ++i) {
        const float dx = all.x[t] - r.x[i], dy = all.y[t] - r.y[i];
        const float d2 = dx * dx + dy * dy;
        if (d2 < reach * reach && (best < 0 || d2 < bestD2)) {
          best = i;
          bestD2 = d2;
        }
      }
      if (best >= 0) expected.emplace_back(best, t);
    }
    std::sort(expected.begin(), expected.end());
    std::vector<std::pair<int, int>> got;
    w.consume([&](const Consumption& c) { got.emplace_back(c.robot, c.tokenIndex); });
    EXPECT_EQ(got, expected) << "iteration " << it;
    if (got != expected) break;
    consumed += static_cast<int64_t>(got.size());
    w.respawn();
    w.advance();
  }
  return consumed;
}

TEST(World, ConsumptionMatchesBruteForceThroughRespawnsAndDrift) {
  EXPECT_GT(consumeAgainstBruteForce(400, 30, 150, 3000), 500);
}

TEST(World, ALargeSwarmsConsumptionMatchesBruteForce) {
  // 300 robots (over kPairwiseRobots: a respawned token finds the near lists through the
  // binned anchors) among 2 x 500 tokens
  EXPECT_GT(consumeAgainstBruteForce(1100, 300, 500, 500), 1000);
}

TEST(World, CrowdedRobotsStayApart) {
  // a 200x200 box with 16 robots all driving forward: constant contact
  const Arena arena = test::walledSquare(200, 4);
  WorldParams p = test::smallParams(200, 16, 0);
  World w(p, arena, 8);
  auto& r = w.robots();
  for (int it = 0; it < 2000; ++it) {
    for (int i = 0; i < p.robotCount; ++i) {
      r.translation[i] = 2;
      r.rotation[i] = (it / 50 + i) % 3 == 0 ? 7.0f : 0.0f;
    }
    w.move();
    w.advance();
  }
  expectNoOverlap(w);
}

TEST(World, MoveRotatesThenTranslates) {
  const Arena arena = test::walledSquare(512, 4);
  WorldParams p = test::smallParams(512, 1, 0);
  World w(p, arena, 1);
  auto& r = w.robots();
  r.x[0] = 256;
  r.y[0] = 256;
  r.headingDeg[0] = 0;
  r.rotation[0] = 90;  // the engine clamps, but move() itself takes what it is given
  r.translation[0] = 2;
  w.move();
  // facing +y (down the image) after the turn, then 2 px along it
  EXPECT_FLOAT_EQ(r.headingDeg[0], 90);
  EXPECT_NEAR(r.x[0], 256, 1e-4);
  EXPECT_NEAR(r.y[0], 258, 1e-4);
  // a wall stops a robot: it stays where it was
  r.x[0] = 4 + 16 + 1;
  r.headingDeg[0] = 180;
  r.rotation[0] = 0;
  r.translation[0] = 2;
  w.move();
  EXPECT_FLOAT_EQ(r.x[0], 21);
}

// a world with one robot and the given tokens at known places
struct TokenWorld {
  Arena arena = test::walledSquare(256, 4);
  WorldParams p;
  std::unique_ptr<World> w;
  TokenWorld(int64_t respawnDelay, int64_t season) {
    p = test::smallParams(256, 1, 1);
    p.respawnDelay = respawnDelay;
    p.seasonLength = season;
    p.tokenValue = 625;
    p.tokenNegativeValue = -400;
    // the first seed whose token 0 leaves room for the approach from the left
    for (uint64_t seed = 1;; ++seed) {
      w = std::make_unique<World>(p, arena, seed);
      const float tx = w->tokens().x[0], ty = w->tokens().y[0];
      if (arena.clearance(tx - 21, ty) > 17 && arena.clearance(tx - 19, ty) > 17) break;
    }
  }
  // puts the robot 3 px before token K (from the left), heading at it
  void aimAt(int k) {
    auto& r = w->robots();
    r.x[0] = w->tokens().x[k] - p.robotRadius - p.tokenRadius - 1;
    r.y[0] = w->tokens().y[k];
    r.headingDeg[0] = 0;
    r.rotation[0] = 0;
    r.translation[0] = 2;
  }
};

TEST(World, ConsumingATokenCreditsItsValueAndReportsIt) {
  TokenWorld tw(500, 0);
  World& w = *tw.w;
  tw.aimAt(0);
  std::vector<Consumption> events;
  w.move();
  w.consume([&](const Consumption& c) { events.push_back(c); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 0);
  EXPECT_EQ(events[0].tokenType, 0);
  EXPECT_EQ(events[0].tokenIndex, 0);
  EXPECT_DOUBLE_EQ(events[0].value, 625);  // type 0 is positive in season 0
  EXPECT_DOUBLE_EQ(w.robots().energy[0], 625);
  EXPECT_FALSE(w.tokens().alive[0]);
  EXPECT_EQ(w.liveTokens(0), 0);
}

TEST(World, TokenRespawnsAfterTheDelayAtANewFreePlace) {
  TokenWorld tw(500, 0);
  World& w = *tw.w;
  const float tx = w.tokens().x[0], ty = w.tokens().y[0];
  tw.aimAt(0);
  const int64_t consumedAt = w.iteration();
  w.move();
  w.consume([](const Consumption&) {});
  w.robots().translation[0] = 0;
  ASSERT_FALSE(w.tokens().alive[0]);
  // gone for iterations consumedAt+1 .. consumedAt+499, back at consumedAt+500
  for (;;) {
    w.respawn();
    w.advance();
    if (w.iteration() == consumedAt + 500) break;
    ASSERT_FALSE(w.tokens().alive[0]) << "back too early, at " << w.iteration();
  }
  ASSERT_TRUE(w.tokens().alive[0]);
  // a new draw over the arena, not the old place nudged (of the 248 x 248 px it may take, the
  // 16 px around the old place are 0.3%; this seed's draw lands far away)
  EXPECT_GE(distance(w.tokens().x[0], w.tokens().y[0], tx, ty), 16.0f)
      << "respawned at (" << w.tokens().x[0] << ", " << w.tokens().y[0] << "), it was at (" << tx
      << ", " << ty << ")";
  const auto& r = w.robots();
  EXPECT_GE(distance(w.tokens().x[0], w.tokens().y[0], r.x[0], r.y[0]), 20.0f);
  EXPECT_GE(w.arena().clearance(w.tokens().x[0], w.tokens().y[0]), 4.0f);
}

TEST(World, SeasonSwapsTokenValuesAtTheRightIteration) {
  WorldParams p;
  p.tokenTypes = 2;
  p.tokenValue = 1150;
  p.tokenNegativeValue = -400;
  p.seasonLength = 5000;
  // season 0: [0, 5000) type 0 positive; season 1: [5000, 10000) type 1 positive
  EXPECT_EQ(p.seasonAt(4999), 0);
  EXPECT_EQ(p.seasonAt(5000), 1);
  EXPECT_DOUBLE_EQ(p.tokenValueAt(0, 4999), 1150);
  EXPECT_DOUBLE_EQ(p.tokenValueAt(1, 4999), -400);
  EXPECT_DOUBLE_EQ(p.tokenValueAt(0, 5000), -400);
  EXPECT_DOUBLE_EQ(p.tokenValueAt(1, 5000), 1150);
  EXPECT_DOUBLE_EQ(p.tokenValueAt(0, 10000), 1150);
  // static: never changes
  p.seasonLength = 0;
  EXPECT_DOUBLE_EQ(p.tokenValueAt(0, 999999), 1150);
  // three types: the positive one cycles 0, 1, 2, 0
  p.tokenTypes = 3;
  p.seasonLength = 100;
  EXPECT_EQ(p.positiveTypeAt(50), 0);
  EXPECT_EQ(p.positiveTypeAt(150), 1);
  EXPECT_EQ(p.positiveTypeAt(250), 2);
  EXPECT_EQ(p.positiveTypeAt(350), 0);
}

TEST(World, ConsumptionUsesTheSeasonOfItsIteration) {
  // a token of type 0 consumed at ITERATION, seasons of 5000: what it was worth
  const auto creditedAt = [](int64_t iteration) {
    TokenWorld tw(500, 5000);
    World& w = *tw.w;
    while (w.iteration() < iteration) w.advance();
    tw.aimAt(0);
    double credited = 0;
    w.move();
    w.consume([&](const Consumption& c) { credited = c.value; });
    return credited;
  };
  EXPECT_DOUBLE_EQ(creditedAt(4999), 625);   // the last iteration of season 0 (not 5000's)
  EXPECT_DOUBLE_EQ(creditedAt(5000), -400);  // type 0 turned negative at 5000
}

TEST(World, ATokenUnderTwoRobotsGoesToTheNearest) {
  const Arena arena = test::walledSquare(256, 4);
  WorldParams p = test::smallParams(256, 2, 1);
  // the first seed whose token is far enough from the walls for two robots beside it
  std::unique_ptr<World> world;
  for (uint64_t seed = 1;; ++seed) {
    world = std::make_unique<World>(p, arena, seed);
    if (arena.clearance(world->tokens().x[0], world->tokens().y[0]) > 45) break;
  }
  World& w = *world;
  auto& r = w.robots();
  const float tx = w.tokens().x[0], ty = w.tokens().y[0];
  // robot 0 ends 18 px left of the token, robot 1 ends 17 px right of it: both overlap
  r.x[0] = tx - 20;
  r.y[0] = ty;
  r.headingDeg[0] = 0;
  r.x[1] = tx + 19;
  r.y[1] = ty;
  r.headingDeg[1] = 180;
  for (int i = 0; i < 2; ++i) {
    r.translation[i] = 2;
    r.rotation[i] = 0;
  }
  w.move();
  std::vector<Consumption> events;
  w.consume([&](const Consumption& c) { events.push_back(c); });
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 1);
}

}  // namespace
}  // namespace swarmsim
