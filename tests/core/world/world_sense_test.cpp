// world_sense_test.cpp — the sense phase through a run: the world's readings, cast in lanes on
// the caster's lane index that follows the grid between steps, are the one-ray fans to the bit
// as robots move and tokens are eaten and come back.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>

#include "sense/ray_caster.h"
#include "simd/heading_trig.h"
#include "swarmsim/rng.h"
#include "world/world.h"
#include "world_test_util.h"

namespace swarmsim {
namespace {

// a run of ROBOTS robots and 2 x TOKENS tokens in the square ARENA (SIDE px) with the study's
// layout, tokens back 5 steps after they are eaten (so the disc grid's counts change every
// step); every fifth step each robot's readings are held to castFan's. SPLIT > 0: every other
// step sensed in two ranges, [0, SPLIT) and [SPLIT, robots), as two threads would
void expectOneRayFansThroughARun(const char* arenaFile, int side, int robots, int tokens,
                                 int split) {
  const Arena arena = Arena::load(std::string(SWARMSIM_SOURCE_DIR "/data/") + arenaFile, side, side);
  WorldParams p = test::smallParams(side, robots, tokens);
  p.rays = parseSensorLayout(kDefaultSensorLayout);
  p.sensorRange = 196;
  p.respawnDelay = 5;
  World w(p, arena, 7);
  // a caster of the world's geometry (64 px cells) that follows no grid: castFan, one ray at a
  // time
  const RayCaster caster(arena, p.sensorRange, 64);
  const size_t rays = p.rays.size();
  std::vector<float> rayCos, raySin;
  for (const RaySpec& ray : p.rays) {
    float c = 0, s = 0;
    headingCosSin(ray.angleDeg, c, s);
    rayCos.push_back(c);
    raySin.push_back(s);
  }
  Rng rng(23);
  RobotArrays& r = w.robots();
  int64_t eaten = 0;
  std::vector<RayHit> one(rays);
  for (int it = 0; it < 200; ++it) {
    if (split > 0 && it % 2 == 1) {
      w.sense(split, p.robotCount);
      w.sense(0, split);
    } else {
      w.sense(0, p.robotCount);
    }
    if (it % 5 == 0) {
      const RayScene scene = w.rayScene();
      for (int i = 0; i < p.robotCount; ++i) {
        float c = 0, s = 0;
        headingCosSin(r.headingDeg[i], c, s);
        caster.castFan(scene, r.x[i], r.y[i], c, s, p.rays.data(), rayCos.data(), raySin.data(),
                       static_cast<int>(rays), p.sensorRange, i, one.data());
        for (size_t k = 0; k < rays; ++k) {
          const RayHit& got = r.hits[static_cast<size_t>(i) * rays + k];
          SCOPED_TRACE("iteration " + std::to_string(it) + " robot " + std::to_string(i) + " ray " +
                       std::to_string(k));
          ASSERT_EQ(std::bit_cast<uint32_t>(got.distance),
                    std::bit_cast<uint32_t>(one[k].distance));
          ASSERT_EQ(got.kind, one[k].kind);
          ASSERT_EQ(got.index, one[k].index);
          ASSERT_EQ(got.type, one[k].type);
        }
      }
    }
    // full speed ahead, turning at random: robots cross cells and eat
    for (int i = 0; i < p.robotCount; ++i) {
      r.translation[i] = p.maxTranslation;
      r.rotation[i] = static_cast<float>(rng.uniform(-15.0, 15.0));
    }
    w.move();
    w.consume([&](const Consumption&) { ++eaten; });
    w.respawn();
    w.advance();
  }
  EXPECT_GT(eaten, 100);
}

TEST(WorldSense, ReadingsThroughARunAreTheOneRayFans) {
  // the study's swarm: its rays in index order
  expectOneRayFansThroughARun("arena_square.png", 1024, 100, 1150, 0);
}

TEST(WorldSense, ALargeSwarmsReadingsInCellOrderAreTheOneRayFans) {
  // over kPairwiseRobots robots: their rays in the order of their cells, sorted every few
  // steps, and in two ranges picked out of that order
  expectOneRayFansThroughARun("arena_square_2048.png", 2048, 400, 2500, 150);
}

}  // namespace
}  // namespace swarmsim
