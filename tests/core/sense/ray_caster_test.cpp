#include "sense/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "ray_scene_util.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

using testing::RandomWorld;

// an open W x H arena whose pixel columns x >= WALLFROM are wall (none when WALLFROM >= W)
Arena columnArena(int width, int height, int wallFrom) {
  std::vector<uint8_t> walls(static_cast<size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y) {
    for (int x = wallFrom; x < width; ++x) walls[static_cast<size_t>(y) * width + x] = 1;
  }
  return Arena::fromWalls(width, height, std::move(walls));
}

// a hand-made scene of explicit robots and tokens (every token live, in a grid of 32 px)
struct HandScene {
  std::vector<float> robotX, robotY, tokenX, tokenY;
  std::vector<int32_t> tokenType;
  RayGrid grid{400, 300, 32};
  RayScene scene() {
    grid.reset(400, 300, 32);
    grid.moveRobots(robotX.data(), robotY.data(), static_cast<int>(robotX.size()), 16);
    for (size_t i = 0; i < tokenX.size(); ++i) {
      grid.insert(RayGrid::tokenKey(static_cast<int32_t>(i)), tokenX[i], tokenY[i], 4);
    }
    RayScene s;
    s.robotX = robotX.data();
    s.robotY = robotY.data();
    s.robotCount = static_cast<int>(robotX.size());
    s.tokenX = tokenX.data();
    s.tokenY = tokenY.data();
    s.tokenType = tokenType.data();
    s.tokenCount = static_cast<int>(tokenX.size());
    s.grid = &grid;
    return s;
  }
};

// both casters give the same reading for a hand-worked case
void expectBoth(const Arena& arena, const RayScene& scene, float ox, float oy, float dx, float dy,
                float range, int ignore, HitKind kind, float distance, int index, int type) {
  const RayCaster caster(arena, range);
  for (const RayHit& hit : {caster.cast(scene, ox, oy, dx, dy, range, ignore),
                            castReference(arena, scene, ox, oy, dx, dy, range, ignore)}) {
    EXPECT_EQ(hit.kind, kind);
    EXPECT_NEAR(hit.distance, distance, 1e-4f);
    EXPECT_EQ(hit.index, index);
    EXPECT_EQ(hit.type, type);
  }
}

TEST(RayCaster, WallColumnAtTwoHundredIsHitAtOneHundred) {
  const Arena arena = columnArena(400, 300, 200);
  HandScene hand;
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 196, -1, HitKind::Wall, 100, -1, -1);
  // at 60 degrees the wall is 100 / cos 60 = 200 px away: out of range 196
  expectBoth(arena, hand.scene(), 100, 100, 0.5f, std::sqrt(3.0f) / 2, 196, -1, HitKind::Nothing,
             196, -1, -1);
  // at 45 degrees: 100 sqrt(2) = 141.42
  const float c = std::sqrt(0.5f);
  expectBoth(arena, hand.scene(), 100, 100, c, c, 196, -1, HitKind::Wall, 100 * std::sqrt(2.0f), -1,
             -1);
}

TEST(RayCaster, TokenAheadIsHitAtItsNearSide) {
  const Arena arena = columnArena(400, 300, 400);
  HandScene hand;
  // radius 4, 50 ahead: 46; at perpendicular offset 3: 50 - sqrt(16 - 9)
  hand.tokenX = {150, 150};
  hand.tokenY = {100, 203};
  hand.tokenType = {1, 0};
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 196, -1, HitKind::Token, 46, 0, 1);
  expectBoth(arena, hand.scene(), 100, 200, 1, 0, 196, -1, HitKind::Token, 50 - std::sqrt(7.0f), 1,
             0);
  // offset 4.5 > radius: missed
  expectBoth(arena, hand.scene(), 100, 198.5f, 1, 0, 196, -1, HitKind::Nothing, 196, -1, -1);
  // behind the origin: missed
  expectBoth(arena, hand.scene(), 100, 100, -1, 0, 90, -1, HitKind::Nothing, 90, -1, -1);
}

TEST(RayCaster, OriginsWellInsideTheBodyAreAtLeastAPixelFromItsEdge) {
  // MODEL.md §3.3's layout starts every ray 8 px or less from the centre of a 16 px body
  EXPECT_TRUE(originsWellInside(parseSensorLayout(kDefaultSensorLayout), 16));
  // 15 px out is 1 px from the edge; 15.5 px, or an origin on the edge, is not
  EXPECT_TRUE(originsWellInside(parseSensorLayout("0,15,90; -9,12,180"), 16));
  EXPECT_FALSE(originsWellInside(parseSensorLayout("0,0,0; 15.5,0,0"), 16));
  EXPECT_FALSE(originsWellInside(parseSensorLayout("16,0,0"), 16));
  // a body of 1 px radius has no such inside
  EXPECT_FALSE(originsWellInside(parseSensorLayout("0,0,0"), 1));
}

TEST(RayCaster, OwnRobotIsIgnoredOthersAreNot) {
  const Arena arena = columnArena(400, 300, 400);
  HandScene hand;
  // robot 0 holds the origin, robot 1 (radius 16) is 100 ahead: hit at 84
  hand.robotX = {100, 200};
  hand.robotY = {100, 100};
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 196, 0, HitKind::Robot, 84, 1, -1);
  // without ignoring, the disc holding the origin is hit at 0
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 196, -1, HitKind::Robot, 0, 0, -1);
  // from inside robot 1, ignoring it, looking back: robot 0 at 100 - 16 - 8 = 76
  expectBoth(arena, hand.scene(), 192, 100, -1, 0, 196, 1, HitKind::Robot, 76, 0, -1);
}

TEST(RayCaster, NothingWithinRangeReadsTheRange) {
  const Arena arena = columnArena(400, 300, 300);
  HandScene hand;
  hand.tokenX = {180};
  hand.tokenY = {100};
  hand.tokenType = {0};
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 50, -1, HitKind::Nothing, 50, -1, -1);
  // the token is at 76: exactly reachable with range 76
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 76, -1, HitKind::Token, 76, 0, 0);
}

TEST(RayCaster, ConsumedTokensAreNotHit) {
  const Arena arena = columnArena(400, 300, 400);
  HandScene hand;
  hand.tokenX = {150, 170};
  hand.tokenY = {100, 100};
  hand.tokenType = {0, 1};
  RayScene scene = hand.scene();
  // token 0 is consumed: out of the grid and no longer alive
  hand.grid.remove(RayGrid::tokenKey(0));
  const std::vector<uint8_t> alive = {0, 1};
  scene.tokenAlive = alive.data();
  expectBoth(arena, scene, 100, 100, 1, 0, 196, -1, HitKind::Token, 66, 1, 1);
}

TEST(RayCaster, WallsWinTiesAndOriginsInWallsHitAtZero) {
  const Arena arena = columnArena(400, 300, 200);
  HandScene hand;
  // a token whose near side is exactly the wall's first column: the wall wins
  hand.tokenX = {204};
  hand.tokenY = {100};
  hand.tokenType = {0};
  expectBoth(arena, hand.scene(), 100, 100, 1, 0, 196, -1, HitKind::Wall, 100, -1, -1);
  // from inside the wall, and from outside the image
  expectBoth(arena, hand.scene(), 250, 100, -1, 0, 196, -1, HitKind::Wall, 0, -1, -1);
  expectBoth(arena, hand.scene(), -5, 100, 1, 0, 196, -1, HitKind::Wall, 0, -1, -1);
  // towards the image edge at y = 0: 100 px up
  expectBoth(arena, hand.scene(), 150, 100, 0, -1, 196, -1, HitKind::Wall, 100, -1, -1);
}

// the exact distance of the object a reading names, for judging near-ties
double referenceDistanceOf(const Arena& arena, const RayScene& scene, const RayHit& hit, float ox,
                           float oy, float dx, float dy, float range) {
  if (hit.kind == HitKind::Nothing) return range;
  if (hit.kind == HitKind::Wall) {
    const RayHit wall = castReference(arena, RayScene{}, ox, oy, dx, dy, range + 2, -1);
    return wall.kind == HitKind::Wall ? wall.distance : 1e9;
  }
  const bool robot = hit.kind == HitKind::Robot;
  const double cx = robot ? scene.robotX[hit.index] : scene.tokenX[hit.index];
  const double cy = robot ? scene.robotY[hit.index] : scene.tokenY[hit.index];
  const double r = robot ? scene.robotRadius : scene.tokenRadius;
  const double fx = cx - ox, fy = cy - oy, along = fx * dx + fy * dy;
  const double across = fx * dy - fy * dx;
  if (fx * fx + fy * fy <= r * r) return 0;
  // a ray grazing the disc within 0.001 px (float rounding decides hit or miss) counts as
  // touching it at its tangent point
  if (along <= 0 || std::abs(across) > r + 1e-3) return 1e9;
  return along - std::sqrt(std::max(0.0, r * r - across * across));
}

// casts COUNT random rays (from robot sensor points and from random free points) and checks the
// fast caster against the reference; returns the number of accepted near-ties
int compareRandomRays(const Arena& arena, const RayScene& scene, int count, uint64_t seed) {
  // the caster that skips walls far from the cells walked, and one that always marches them
  const RayCaster caster(arena, 196, scene.grid != nullptr ? scene.grid->cellSize() : 0.0f);
  const RayCaster marching(arena, 196);
  Rng rng(seed);
  int nearTies = 0, hitsSeen = 0;
  for (int k = 0; k < count; ++k) {
    // an origin: a sensor point of a random robot (ignoring it), or any point of the image
    float ox = 0, oy = 0;
    int ignore = -1;
    const double angle = rng.uniform(0, 2 * M_PI);
    const auto dx = static_cast<float>(std::cos(angle)), dy = static_cast<float>(std::sin(angle));
    if (k % 4 != 3 && scene.robotCount > 0) {
      ignore = static_cast<int>(rng.below(scene.robotCount));
      const float lateral = static_cast<float>(rng.uniform(-8, 8));
      ox = scene.robotX[ignore] - lateral * dy;
      oy = scene.robotY[ignore] + lateral * dx;
    } else {
      ox = static_cast<float>(rng.uniform(-4, arena.width() + 4));
      oy = static_cast<float>(rng.uniform(-4, arena.height() + 4));
    }
    const float range = k % 8 == 5 ? static_cast<float>(rng.uniform(0, 196)) : 196.0f;
    const RayHit fast = caster.cast(scene, ox, oy, dx, dy, range, ignore);
    const RayHit ref = castReference(arena, scene, ox, oy, dx, dy, range, ignore);
    const RayHit marched = marching.cast(scene, ox, oy, dx, dy, range, ignore);
    // skipping walls changes nothing, to the bit
    EXPECT_EQ(fast.distance, marched.distance) << k;
    EXPECT_EQ(fast.kind, marched.kind) << k;
    EXPECT_EQ(fast.index, marched.index) << k;
    hitsSeen += ref.kind != HitKind::Nothing;
    // distances agree within 1 px; the object is the same unless its exact distance is within
    // 1 px of the reference's nearest (a genuine near-tie)
    const std::string where = "ray " + std::to_string(k) + " from (" + std::to_string(ox) + "," +
                              std::to_string(oy) + ") dir (" + std::to_string(dx) + "," +
                              std::to_string(dy) + ") range " + std::to_string(range);
    EXPECT_NEAR(fast.distance, ref.distance, 1.0) << where;
    EXPECT_LE(fast.distance, range) << where;
    if (fast.kind != ref.kind || fast.index != ref.index) {
      const double other = referenceDistanceOf(arena, scene, fast, ox, oy, dx, dy, range);
      EXPECT_NEAR(other, ref.distance, 1.0)
          << where << ": fast " << hitKindName(fast.kind) << " " << fast.index << ", reference "
          << hitKindName(ref.kind) << " " << ref.index;
      ++nearTies;
    } else {
      EXPECT_EQ(fast.type, ref.type) << where;
      // a disc's distance is exact ray-circle geometry on both sides: far closer than 1 px
      if (ref.kind == HitKind::Robot || ref.kind == HitKind::Token) {
        EXPECT_NEAR(fast.distance, ref.distance, 0.01) << where;
      }
    }
    if (::testing::Test::HasFailure()) break;
  }
  // the world is cluttered enough that most rays hit something
  EXPECT_GT(hitsSeen, count / 2);
  return nearTies;
}

TEST(RayCaster, AgreesWithReferenceInClutteredObstacleArena) {
  const Arena arena = Arena::load(
      std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data/arena_obstacles.png", 1024, 1024);
  const RandomWorld world(arena, 100, 2300, 2, 64, 17);
  ASSERT_EQ(world.robotX.size(), 100u);
  ASSERT_GT(world.tokenX.size(), 2000u);
  const int nearTies = compareRandomRays(arena, world.scene(), 100000, 99);
  RecordProperty("nearTies", nearTies);
  // near-ties are rare: fewer than 1 in 1000 rays
  EXPECT_LT(nearTies, 100);
}

TEST(RayCaster, AgreesWithReferenceForOtherCellSizes) {
  // the grid walk must not depend on the cell size: smaller and larger than the robots
  const Arena arena =
      Arena::load(std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data/arena_small.png", 256, 256);
  for (const float cellSize : {5.0f, 17.0f, 64.0f, 300.0f}) {
    const RandomWorld world(arena, 12, 200, 3, cellSize, 23);
    SCOPED_TRACE("cell size " + std::to_string(cellSize));
    compareRandomRays(arena, world.scene(), 10000, 7);
  }
}

TEST(RayCaster, AgreesWithReferenceWithoutGrids) {
  // no grids: every robot and every token is tested
  const Arena arena =
      Arena::load(std::filesystem::path(SWARMSIM_SOURCE_DIR) / "data/arena_small.png", 256, 256);
  const RandomWorld world(arena, 10, 150, 2, 32, 31);
  RayScene scene = world.scene();
  scene.grid = nullptr;
  compareRandomRays(arena, scene, 5000, 3);
}

}  // namespace
}  // namespace swarmsim
