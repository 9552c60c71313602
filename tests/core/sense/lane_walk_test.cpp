// lane_walk_test.cpp — the fans cast in lanes (RayCaster::castFans, laneWalk) are the one-ray
// fans (castFan) to the bit: the same hit, kind, index and type for every ray.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "ray_scene_util.h"
#include "sense/lane_walk.h"
#include "sense/ray_caster.h"
#include "swarmsim/rng.h"
#include "swarmsim/sensors.h"

namespace swarmsim {
namespace {

using testing::RandomWorld;

// robots' poses and the layout's angles, for castFan and castFans alike
struct Fans {
  std::vector<RaySpec> rays;
  std::vector<float> rayCos, raySin;
  std::vector<float> x, y, c, s;

  Fans(const std::string& layout, const RandomWorld& world, uint64_t seed, bool rightAngles)
      : rays(parseSensorLayout(layout)) {
    for (const RaySpec& ray : rays) {
      const double a = ray.angleDeg * std::numbers::pi / 180.0;
      rayCos.push_back(static_cast<float>(std::cos(a)));
      raySin.push_back(static_cast<float>(std::sin(a)));
    }
    Rng rng(seed);
    for (size_t i = 0; i < world.robotX.size(); ++i) {
      x.push_back(world.robotX[i]);
      y.push_back(world.robotY[i]);
      // some headings along the axes (cos and sin exactly 0 or +-1), so that some rays have a
      // direction component of 0
      const bool alongAxis = rightAngles && i % 3 == 0;
      const double h = alongAxis ? static_cast<double>(i % 4) * std::numbers::pi / 2.0
                                 : rng.uniform() * 2.0 * std::numbers::pi;
      const float cosine = static_cast<float>(std::cos(h)), sine = static_cast<float>(std::sin(h));
      c.push_back(alongAxis ? std::round(cosine) : cosine);
      s.push_back(alongAxis ? std::round(sine) : sine);
    }
  }
  int count() const { return static_cast<int>(rays.size()); }
};

// every robot's fan both ways; returns how many rays hit something other than nothing. The
// lanes twice: by a caster that builds its lane index per call, and by one that follows the
// grid (RayCaster::follow), each stepping one group of a cell at a time, two, and as the
// grid's fill decides (RayCaster::LaneSteps). With each of the promises (SceneGuarantees) that
// hold: where the layout's origins lie within the bodies, at least 1 px from the edge (RandomWorld
// places no robot on another and no token under a robot), clearOrigins; the tokens' types
// type-major (tokensPerType, which the readings work out instead of reading); and, where every disc
// has its kind's radius (RADIISHARED), sharedRadii
int expectSameFans(const Arena& arena, const RandomWorld& world, const Fans& fans, float range,
                   float casterCell, bool radiiShared = true) {
  RayCaster caster(arena, range, casterCell);
  RayCaster followed(arena, range, casterCell);
  followed.follow(world.grid);
  const int robots = static_cast<int>(fans.x.size()), count = fans.count();
  const bool clearLayout = originsWellInside(fans.rays, world.robotRadius);
  // (the type-major types: ceil(tokens / 3) of each of 3 types)
  const int perType = (static_cast<int>(world.tokenX.size()) + 2) / 3;
  std::vector<int32_t> typeMajor(world.tokenX.size());
  for (size_t t = 0; t < typeMajor.size(); ++t) typeMajor[t] = static_cast<int32_t>(t) / perType;
  int hits = 0;
  for (int mode = 0; mode < 12; ++mode) {
    const RayCaster::LaneSteps steps[3] = {RayCaster::LaneSteps::ByFill,
                                           RayCaster::LaneSteps::OneGroup,
                                           RayCaster::LaneSteps::TwoGroups};
    caster.setLaneSteps(steps[mode / 4]);
    followed.setLaneSteps(steps[mode / 4]);
    const int promised = mode % 4;
    if (promised == 1 && !clearLayout) continue;
    if (promised == 3 && !radiiShared) continue;
    RayScene scene = world.scene();
    SceneGuarantees promises;
    promises.clearOrigins = promised == 1;
    promises.sharedRadii = promised != 0 && radiiShared;
    if (promised == 2) {
      scene.tokenType = typeMajor.data();
      promises.tokensPerType = perType;
      promises.tokenTypes = 3;
    }
    std::vector<RayHit> one(static_cast<size_t>(robots * count));
    for (int i = 0; i < robots; ++i) {
      caster.castFan(scene, fans.x[i], fans.y[i], fans.c[i], fans.s[i], fans.rays.data(),
                     fans.rayCos.data(), fans.raySin.data(), count, range, i,
                     one.data() + static_cast<size_t>(i * count));
    }
    std::vector<RayHit> lanes(static_cast<size_t>(robots * count)), indexed(lanes.size());
    caster.castFans(scene, promises, 0, robots, fans.x.data(), fans.y.data(), fans.c.data(),
                    fans.s.data(), fans.rays.data(), fans.rayCos.data(), fans.raySin.data(), count,
                    range, lanes.data());
    followed.castFans(scene, promises, 0, robots, fans.x.data(), fans.y.data(), fans.c.data(),
                      fans.s.data(), fans.rays.data(), fans.rayCos.data(), fans.raySin.data(),
                      count, range, indexed.data());
    // and in another order: the robots shuffled (each robot's fan to its own place)
    std::vector<int32_t> order(static_cast<size_t>(robots));
    for (int i = 0; i < robots; ++i) order[static_cast<size_t>(i)] = i;
    Rng shuffle(static_cast<uint64_t>(77 + mode));
    for (int i = robots - 1; i > 0; --i) {
      const auto j = static_cast<int>(shuffle.uniform() * (i + 1));
      std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(std::min(j, i))]);
    }
    std::vector<RayHit> ordered(lanes.size());
    followed.castFansInOrder(scene, promises, order.data(), 0, robots, fans.x.data(), fans.y.data(),
                             fans.c.data(), fans.s.data(), fans.rays.data(), fans.rayCos.data(),
                             fans.raySin.data(), count, range, ordered.data());
    hits = 0;
    for (size_t q = 0; q < lanes.size(); ++q) {
      const RayHit& a = lanes[q];
      const RayHit& b = one[q];
      const RayHit& i = indexed[q];
      const RayHit& o = ordered[q];
      EXPECT_EQ(std::bit_cast<uint32_t>(o.distance), std::bit_cast<uint32_t>(b.distance));
      EXPECT_EQ(o.kind, b.kind);
      EXPECT_EQ(o.index, b.index);
      EXPECT_EQ(o.type, b.type);
      EXPECT_EQ(std::bit_cast<uint32_t>(i.distance), std::bit_cast<uint32_t>(b.distance));
      EXPECT_EQ(i.kind, b.kind);
      EXPECT_EQ(i.index, b.index);
      EXPECT_EQ(i.type, b.type);
      SCOPED_TRACE("robot " + std::to_string(q / static_cast<size_t>(count)) + " ray " +
                   std::to_string(q % static_cast<size_t>(count)) + " mode " +
                   std::to_string(mode));
      EXPECT_EQ(std::bit_cast<uint32_t>(a.distance), std::bit_cast<uint32_t>(b.distance))
          << a.distance << " vs " << b.distance;
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_EQ(a.index, b.index);
      EXPECT_EQ(a.type, b.type);
      if (b.kind != HitKind::Nothing) ++hits;
    }
  }
  return hits;
}

Arena dataArena(const char* name, int w, int h) {
  return Arena::load(std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data" / name, w, h);
}

TEST(LaneWalk, ReportsWhetherItRunsHere) {
  // (on a processor without AVX-512 castFans is castFan robot by robot, and the tests below
  // still check that)
  RecordProperty("laneWalkSupported", laneWalkSupported() ? "yes" : "no");
  if (!laneWalkSupported()) GTEST_SKIP() << "no AVX-512 here: castFans runs castFan per robot";
}

TEST(LaneWalk, StepsAPairOfGroupsWhereOneCellInThreeHoldsMoreThanFour) {
  // 1 of 3, 2 of 6, 86 of 256 (258 >= 256) a pair; 1 of 4, 85 of 256 (255 < 256) one group
  EXPECT_EQ(RayCaster::groupsPerStepByFill(1, 3), 2);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(2, 6), 2);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(86, 256), 2);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(256, 256), 2);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(1, 4), 1);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(85, 256), 1);
  EXPECT_EQ(RayCaster::groupsPerStepByFill(0, 256), 1);
}

TEST(LaneWalk, RejectsStepsOtherThanOneGroupOrAPairInEvenCells) {
  if (!laneWalkSupported()) GTEST_SKIP() << "no AVX-512 here";
  const RayGrid::Group none[4]{};
  const int32_t words[4]{};
  const LaneRays rays{};
  const LaneHits hits{};
  LaneGrid grid{none, 3, words, 1, 1};
  grid.groupsPerStep = 2;  // a pair would reach past a cell of three groups
  EXPECT_THROW(laneWalk(grid, rays, 0, 10, hits, false), std::invalid_argument);
  grid.groupsPerStep = 3;
  grid.groupsPerCell = 4;
  EXPECT_THROW(laneWalk(grid, rays, 0, 10, hits, false), std::invalid_argument);
  grid.groupsPerStep = 0;
  EXPECT_THROW(laneWalk(grid, rays, 0, 10, hits, false), std::invalid_argument);
}

TEST(LaneWalk, StudySquareMatchesOneRayWalksToTheBit) {
  // the study's world: 100 robots, 2 x 1150 tokens, 64 px cells shared with the wall cells;
  // 800 rays, so two streams of 512 and 288
  const Arena arena = dataArena("arena_square.png", 1024, 1024);
  const RandomWorld world(arena, 100, 2300, 2, 64, 5);
  const Fans fans(kDefaultSensorLayout, world, 11, true);
  const int hits = expectSameFans(arena, world, fans, 196, 64);
  EXPECT_GT(hits, 300);
}

TEST(LaneWalk, ObstacleArenaAndOtherLayoutsMatch) {
  // the cluttered arena (no wall boxes: the march), and layouts of 7, 3 and 1 rays (streams
  // that do not end on a whole flight, fans across two streams)
  const Arena arena = dataArena("arena_obstacles.png", 1024, 1024);
  const RandomWorld world(arena, 100, 2300, 2, 64, 7);
  for (const char* layout : {"0,-8,0; 0,8,0; 0,-8,180; 0,8,180; 0,0,-90; 0,0,-45; 0,0,45",
                             "16,0,0; 0,16,90; -16,0,180", "0,0,30"}) {
    SCOPED_TRACE(layout);
    const Fans fans(layout, world, 13, true);
    expectSameFans(arena, world, fans, 196, 64);
  }
}

TEST(LaneWalk, CellSizesWallCellsAndRangesMatch) {
  // cells smaller than a token, cells holding dozens of discs (several groups per cell), a
  // caster whose wall cells do not match the grid (every ray near walls), long rays that
  // leave the grid
  const Arena arena = dataArena("arena_small.png", 256, 256);
  for (const float cellSize : {5.0f, 17.0f, 64.0f, 300.0f}) {
    const RandomWorld world(arena, 12, 200, 3, cellSize, 23);
    for (const float casterCell : {cellSize, 0.0f}) {
      for (const float range : {40.0f, 196.0f, 600.0f}) {
        SCOPED_TRACE("cell " + std::to_string(cellSize) + " caster cell " +
                     std::to_string(casterCell) + " range " + std::to_string(range));
        const Fans fans(kDefaultSensorLayout, world, 17, true);
        expectSameFans(arena, world, fans, range, casterCell);
      }
    }
  }
}

// forty random robots among 600 tokens in the study's square, their fans and a caster, for
// the tests of casts over part of a swarm (WORLD and FAN seed the world and the headings)
struct FortyRobots {
  FortyRobots(uint64_t worldSeed, uint64_t fanSeed)
      : world(arena, 40, 600, 2, 64, worldSeed),
        fans(kDefaultSensorLayout, world, fanSeed, false) {}
  // robot I's fan cast on its own into ONE
  void castOne(int i, RayHit* one) const {
    caster.castFan(world.scene(), fans.x[i], fans.y[i], fans.c[i], fans.s[i], fans.rays.data(),
                   fans.rayCos.data(), fans.raySin.data(), fans.count(), 196, i, one);
  }

  const Arena arena = dataArena("arena_square.png", 1024, 1024);
  const RandomWorld world;
  const Fans fans;
  const RayCaster caster{arena, 196, 64};
  // what a cast over part of the swarm must leave where it does not write
  static constexpr RayHit kSentinel{-1.0f, HitKind::Wall, 99, 99};
};

TEST(LaneWalk, RobotSubrangesWriteOnlyTheirRays) {
  // castFans over robots [begin, end) writes end - begin fans from OUT, each robot skipping
  // itself
  const FortyRobots forty(3, 19);
  const RandomWorld& world = forty.world;
  const Fans& fans = forty.fans;
  const int count = fans.count();
  std::vector<RayHit> out(static_cast<size_t>(12 * count + 1), FortyRobots::kSentinel);
  forty.caster.castFans(world.scene(), SceneGuarantees{}, 10, 22, fans.x.data(), fans.y.data(),
                        fans.c.data(), fans.s.data(), fans.rays.data(), fans.rayCos.data(),
                        fans.raySin.data(), count, 196, out.data());
  EXPECT_EQ(out.back().distance, -1.0f);
  std::vector<RayHit> one(static_cast<size_t>(count));
  for (int i = 10; i < 22; ++i) {
    forty.castOne(i, one.data());
    for (int k = 0; k < count; ++k) {
      const RayHit& a = out[static_cast<size_t>((i - 10) * count + k)];
      EXPECT_EQ(std::bit_cast<uint32_t>(a.distance),
                std::bit_cast<uint32_t>(one[static_cast<size_t>(k)].distance));
      EXPECT_EQ(a.index, one[static_cast<size_t>(k)].index);
      // a robot never sees itself
      EXPECT_FALSE(a.kind == HitKind::Robot && a.index == i);
    }
  }
}

TEST(LaneWalk, OrderedFansWriteOnlyTheRobotsListed) {
  // castFansInOrder over entries [begin, end) of an order writes the fans of the robots listed
  // there, each at its own robot's place, and nothing else
  const FortyRobots forty(5, 23);
  const RandomWorld& world = forty.world;
  const Fans& fans = forty.fans;
  const int count = fans.count();
  std::vector<RayHit> out(static_cast<size_t>(40 * count), FortyRobots::kSentinel);
  const std::vector<int32_t> order{39, 7, 8, 0, 21, 22, 3, 30};
  forty.caster.castFansInOrder(world.scene(), SceneGuarantees{}, order.data(), 1, 7, fans.x.data(),
                               fans.y.data(), fans.c.data(), fans.s.data(), fans.rays.data(),
                               fans.rayCos.data(), fans.raySin.data(), count, 196, out.data());
  std::vector<RayHit> one(static_cast<size_t>(count));
  for (int i = 0; i < 40; ++i) {
    const bool listed = std::find(order.begin() + 1, order.begin() + 7, i) != order.begin() + 7;
    forty.castOne(i, one.data());
    for (int k = 0; k < count; ++k) {
      const RayHit& a = out[static_cast<size_t>(i * count + k)];
      const RayHit& b = listed ? one[static_cast<size_t>(k)] : FortyRobots::kSentinel;
      EXPECT_EQ(std::bit_cast<uint32_t>(a.distance), std::bit_cast<uint32_t>(b.distance))
          << "robot " << i << " ray " << k;
      EXPECT_EQ(a.kind, b.kind);
      EXPECT_EQ(a.index, b.index);
      EXPECT_EQ(a.type, b.type);
    }
  }
}

TEST(LaneWalk, RobotsInsideTheirNeighboursAndTokensUnderOrigins) {
  // a hand scene: a ray starting inside a token (hit at 0), two robots overlapping (each sees
  // the other at 0 from its centre rays)
  const Arena arena = dataArena("arena_small.png", 256, 256);
  RandomWorld world(arena, 0, 0, 1, 32, 1);
  world.robotX = {100, 110};
  world.robotY = {100, 100};
  world.tokenX = {140};
  world.tokenY = {100};
  world.tokenType = {0};
  world.grid.moveRobots(world.robotX.data(), world.robotY.data(), 2, world.robotRadius);
  world.grid.insert(RayGrid::tokenKey(0), 140, 100, world.tokenRadius);
  Fans fans("0,0,0; 40,0,0; 0,0,180", world, 1, false);
  fans.c = {1, 1};
  fans.s = {0, 0};
  const int hits = expectSameFans(arena, world, fans, 196, 32);
  EXPECT_GT(hits, 3);
  // one robot and no tokens: the walls alone
  const RandomWorld lone(arena, 1, 0, 1, 32, 2);
  const Fans loneFans(kDefaultSensorLayout, lone, 3, true);
  expectSameFans(arena, lone, loneFans, 196, 32);
}

TEST(LaneWalk, TokensOfUnlikeRadiiKeepTheirOwn) {
  // a token of radius 7 among tokens of 4: the radii are not shared (no promise), and the
  // lane walks load each disc's own (the forward ray from the centre meets it at 40 - 7 px)
  const Arena arena = dataArena("arena_small.png", 256, 256);
  RandomWorld world(arena, 0, 0, 1, 32, 1);
  world.robotX = {100};
  world.robotY = {100};
  world.tokenX = {140, 100};
  world.tokenY = {100, 160};
  world.tokenType = {0, 0};
  world.grid.moveRobots(world.robotX.data(), world.robotY.data(), 1, world.robotRadius);
  world.grid.insert(RayGrid::tokenKey(0), 140, 100, 7);
  world.grid.insert(RayGrid::tokenKey(1), 100, 160, world.tokenRadius);
  Fans fans("0,0,0; 0,0,90; 0,3,0", world, 1, false);
  fans.c = {1};
  fans.s = {0};
  expectSameFans(arena, world, fans, 196, 32, false);
  const RayCaster caster(arena, 196, 32);
  std::vector<RayHit> out(3);
  caster.castFans(world.scene(), SceneGuarantees{}, 0, 1, fans.x.data(), fans.y.data(),
                  fans.c.data(), fans.s.data(), fans.rays.data(), fans.rayCos.data(),
                  fans.raySin.data(), 3, 196, out.data());
  EXPECT_EQ(out[0].kind, HitKind::Token);
  EXPECT_EQ(out[0].distance, 33.0f);
  EXPECT_EQ(out[1].kind, HitKind::Token);
  EXPECT_EQ(out[1].distance, 56.0f);
}

// robots at the edges of ARENA (256 x 256), the first ray of the first four starting outside
// the image: castFans is castFan, and those rays read a wall at 0
void expectOutsideOriginsMatch(const Arena& arena) {
  RandomWorld world(arena, 0, 0, 1, 32, 1);
  world.robotX = {20, 236, 100, 128, 40};
  world.robotY = {100, 50, 20, 236, 40};
  world.grid.moveRobots(world.robotX.data(), world.robotY.data(), 5, world.robotRadius);
  Fans fans("30,0,0; 0,0,0; 30,0,90; 10,0,-60; 30,5,180", world, 1, false);
  fans.c = {-1, 1, 0, 0, -0.6f};
  fans.s = {0, 0, -1, 1, -0.8f};
  expectSameFans(arena, world, fans, 196, 32);
  const RayCaster caster(arena, 196, 32);
  std::vector<RayHit> out(static_cast<size_t>(5 * fans.count()));
  caster.castFans(world.scene(), SceneGuarantees{}, 0, 5, fans.x.data(), fans.y.data(),
                  fans.c.data(), fans.s.data(), fans.rays.data(), fans.rayCos.data(),
                  fans.raySin.data(), fans.count(), 196, out.data());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(out[static_cast<size_t>(i * fans.count())].kind, HitKind::Wall);
    EXPECT_EQ(out[static_cast<size_t>(i * fans.count())].distance, 0.0f);
  }
}

TEST(LaneWalk, OriginsOutsideTheImageMeetTheOutsideWall) {
  // an arena without wall pixels (only the outside's boxes) and one whose edges are wall (no
  // box outside), rays starting beyond the image or inside it, some along the axes
  for (const Arena& arena : {Arena::fromWalls(256, 256, std::vector<uint8_t>(256 * 256, 0)),
                             dataArena("arena_small.png", 256, 256)}) {
    ASSERT_TRUE(arena.wallBoxes().usable());
    expectOutsideOriginsMatch(arena);
  }
}

}  // namespace
}  // namespace swarmsim
