// wander through its descriptor: steering away from obstacles, ignoring tokens, the csv log.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "plugin_test_support.h"
#include "swarmsim/plugin.h"

extern "C" const swarmsim::PluginDescriptor* swarmsim_plugin_descriptor();

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

using testing::ScratchRunOutput;
using testing::StillWorld;

// a wander plugin built from properties text, with one controller
class WanderTest : public ::testing::Test {
 protected:
  void make(const std::string& properties, const std::string& layout = kDefaultSensorLayout) {
    const PluginDescriptor* descriptor = swarmsim_plugin_descriptor();
    Schema schema;
    schema.add(descriptor->keys());
    config_ = validate(schema, parsePropertiesText(properties, "test.properties", "."));
    world_.rays = parseSensorLayout(layout);
    plugin_ = descriptor->create(PluginEnv{config_, world_, 42, output_});
    controller_ = plugin_->makeController(0);
    hits_.assign(world_.rays.size(), RayHit{world_.sensorRange, HitKind::Nothing, -1, -1});
  }
  // one control step with the current hits
  Actuators step() {
    RobotSensors sensors{hits_.data(), static_cast<int>(hits_.size()), world_.sensorRange};
    RobotContext ctx;
    ctx.rng = &rng_;
    Actuators out;
    controller_->control(sensors, out, ctx);
    return out;
  }
  // ray index of the default layout with this angle (and lateral offset)
  int ray(float angleDeg, float lateral = 0) const {
    for (size_t k = 0; k < world_.rays.size(); ++k)
      if (world_.rays[k].angleDeg == angleDeg && world_.rays[k].lateral == lateral)
        return static_cast<int>(k);
    return -1;
  }

  WorldParams world_;
  Config config_;
  ScratchRunOutput output_{"wander"};
  Rng rng_{7};
  std::unique_ptr<Plugin> plugin_;
  std::unique_ptr<Controller> controller_;
  std::vector<RayHit> hits_;
};

constexpr const char* kQuiet = "gWanderNoiseDeg = 0\n";

TEST_F(WanderTest, DescriptorNamesThePluginAndItsKeys) {
  const PluginDescriptor* descriptor = swarmsim_plugin_descriptor();
  EXPECT_EQ(descriptor->apiVersion, kPluginApiVersion);
  EXPECT_STREQ(descriptor->name, "wander");
  std::vector<std::string> names;
  for (const KeyDecl& key : descriptor->keys()) names.push_back(key.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gWanderSpeed", "gWanderTurnGain", "gWanderNoiseDeg",
                                             "gWanderCsv"}));
}

TEST_F(WanderTest, OpenSpaceMeansFullSpeedStraightAhead) {
  make(kQuiet);
  const Actuators out = step();
  EXPECT_FLOAT_EQ(out.translation, world_.maxTranslation);
  EXPECT_FLOAT_EQ(out.rotation, 0.0f);
}

TEST_F(WanderTest, TurnsAwayFromTheNearerSide) {
  make(kQuiet);
  // a wall close on the right (+45 degrees): turn left, slow down
  hits_[ray(45)] = RayHit{30, HitKind::Wall, -1, -1};
  const Actuators right = step();
  EXPECT_LT(right.rotation, 0.0f);
  EXPECT_LT(right.translation, world_.maxTranslation);
  // a robot close on the left (-45 degrees): turn right
  hits_[ray(45)] = RayHit{world_.sensorRange, HitKind::Nothing, -1, -1};
  hits_[ray(-45)] = RayHit{30, HitKind::Robot, -1, -1};
  EXPECT_GT(step().rotation, 0.0f);
  // the closer obstacle wins
  hits_[ray(45)] = RayHit{100, HitKind::Wall, -1, -1};
  EXPECT_GT(step().rotation, 0.0f);
}

TEST_F(WanderTest, AWallStraightAheadStopsAndTurns) {
  make(kQuiet);
  hits_[ray(0, -8)] = RayHit{0, HitKind::Wall, -1, -1};
  hits_[ray(0, 8)] = RayHit{0, HitKind::Wall, -1, -1};
  const Actuators out = step();
  EXPECT_FLOAT_EQ(out.translation, 0.0f);
  EXPECT_FLOAT_EQ(std::abs(out.rotation), world_.maxRotationDeg);
}

TEST_F(WanderTest, TokensAreNotObstacles) {
  make(kQuiet);
  for (RayHit& hit : hits_) hit = RayHit{5, HitKind::Token, 1, 3};
  const Actuators out = step();
  EXPECT_FLOAT_EQ(out.translation, world_.maxTranslation);
  EXPECT_FLOAT_EQ(out.rotation, 0.0f);
}

TEST_F(WanderTest, ObstaclesBehindDoNotSteer) {
  make(kQuiet);
  hits_[ray(180, 8)] = RayHit{10, HitKind::Robot, -1, -1};
  const Actuators out = step();
  EXPECT_FLOAT_EQ(out.translation, world_.maxTranslation);
  EXPECT_NEAR(out.rotation, 0.0f, 1e-3f);
}

// the controller's rule for one set of readings, written plainly (ray by ray, the pushes added
// in ray order), with the robot's habit PREFERRED
Actuators wanderRule(const std::vector<RaySpec>& rays, const std::vector<RayHit>& hits, float range,
                     float maxTranslation, float maxRotationDeg, float preferred) {
  float pushLeft = 0, pushRight = 0, ahead = 0;
  for (size_t k = 0; k < rays.size(); ++k) {
    const float angle = rays[k].angleDeg * (std::numbers::pi_v<float> / 180.0f);
    const float cosAngle = std::cos(angle), sinAngle = std::sin(angle);
    const bool obstacle = hits[k].kind == HitKind::Wall || hits[k].kind == HitKind::Robot;
    const float nearness = std::clamp(1.0f - hits[k].distance / range, 0.0f, 1.0f);
    const float closeness = obstacle ? nearness * nearness : 0.0f;
    const float push = closeness * (0.5f * (1.0f + cosAngle));
    const float hitLateral = rays[k].lateral + hits[k].distance * sinAngle;
    if (hitLateral > 0) pushLeft += push;
    if (hitLateral < 0) pushRight += push;
    if (cosAngle > 0.5f) ahead = std::max(ahead, closeness);
  }
  const float side = pushRight - pushLeft;
  const float escape = side > 0 ? 1.0f : side < 0 ? -1.0f : preferred;
  const float turn = std::clamp(side + ahead * escape, -1.0f, 1.0f);
  Actuators out;
  out.translation = maxTranslation * 1.0f * (1.0f - ahead);
  out.rotation = std::clamp(maxRotationDeg * 1.0f * turn + 0.0f, -maxRotationDeg, maxRotationDeg);
  return out;
}

// the readings of ROBOTS robots of RAYS rays each: random kinds and distances (in and beyond the
// range, some at 0 and at the range exactly), garbage in the padding after each kind
std::vector<RayHit> randomHits(Rng& draw, int robots, int rays, float range) {
  std::vector<RayHit> hits(static_cast<size_t>(robots) * rays);
  for (RayHit& hit : hits) {
    const int kind = static_cast<int>(draw.below(4));
    const int pick = static_cast<int>(draw.below(10));
    const float distance = pick == 0   ? 0.0f
                           : pick == 1 ? range
                                       : static_cast<float>(draw.uniform() * 1.2 * range);
    hit = RayHit{distance, static_cast<HitKind>(kind), kind == 3 ? 1 : -1,
                 static_cast<int32_t>(draw.below(100))};
    const uint8_t padding[3] = {static_cast<uint8_t>(draw.below(256)),
                                static_cast<uint8_t>(draw.below(256)),
                                static_cast<uint8_t>(draw.below(256))};
    std::memcpy(reinterpret_cast<unsigned char*>(&hit) + offsetof(RayHit, kind) + 1, padding, 3);
  }
  return hits;
}

// whatever the layout's size and whatever the padding after a reading's kind holds, the
// controller gives the plain rule's actuators to the bit
TEST_F(WanderTest, TheControllerGivesThePlainRuleToTheBit) {
  const std::vector<std::string> layouts = {
      kDefaultSensorLayout,                                        // 8: two quads
      "0,-8,0; 0,8,0; 0,0,-90; 0,0,-45; 0,0,45; 0,0,90; 0,0,180",  // 7: a quad and three
      "0,0,-30; 0,0,30; 0,0,150",                                  // 3: none
      "2,-6,-10; 2,6,10; 0,-4,-60; 0,4,60; 0,0,120",               // 5: a quad and one
  };
  Rng draw(2024);
  for (const std::string& layout : layouts) {
    make(kQuiet, layout);
    const float range = world_.sensorRange;
    int compared = 0;
    for (int round = 0; round < 3000; ++round) {
      hits_ = randomHits(draw, 1, static_cast<int>(world_.rays.size()), range);
      const Actuators got = step();
      const Actuators right =
          wanderRule(world_.rays, hits_, range, world_.maxTranslation, world_.maxRotationDeg, 1.0f);
      const Actuators left = wanderRule(world_.rays, hits_, range, world_.maxTranslation,
                                        world_.maxRotationDeg, -1.0f);
      ASSERT_EQ(std::memcmp(&got.translation, &right.translation, sizeof(float)), 0)
          << layout << " round " << round;
      // (the habit decides only when both sides push alike)
      const bool asRight = std::memcmp(&got.rotation, &right.rotation, sizeof(float)) == 0;
      const bool asLeft = std::memcmp(&got.rotation, &left.rotation, sizeof(float)) == 0;
      ASSERT_TRUE(asRight || asLeft) << layout << " round " << round << ": " << got.rotation
                                     << " vs " << right.rotation << " / " << left.rotation;
      compared += right.rotation != left.rotation ? 0 : 1;
    }
    // most rounds steer the same with either habit, so the rotation was truly compared
    EXPECT_GT(compared, 1000) << layout;
  }
}

// the engine hands the plugin ranges of robots (four at a time in vectors, the rest one by
// one): every robot gets, to the bit, what its own controller gives it, noise draws included,
// for ranges of any length and start, and for readings of unlike lengths (one by one then)
TEST_F(WanderTest, RangesOfRobotsGetWhatEachRobotsControllerGives) {
  for (const std::string& layout :
       {std::string(kDefaultSensorLayout), std::string("0,0,-30; 0,0,30; 0,0,150")}) {
    make("gWanderNoiseDeg = 5\n", layout);
    constexpr int kRobots = 13;
    std::vector<std::unique_ptr<Controller>> controllers;
    for (int i = 0; i < kRobots; ++i) controllers.push_back(plugin_->makeController(i));
    const int rays = static_cast<int>(world_.rays.size());
    const float range = world_.sensorRange;
    std::vector<Rng> ranged, alone;
    for (int i = 0; i < kRobots; ++i) ranged.emplace_back(1000 + i);
    alone = ranged;
    Rng draw(99);
    int differentTurns = 0;
    for (int round = 0; round < 400; ++round) {
      const std::vector<RayHit> hits = randomHits(draw, kRobots, rays, range);
      // a range [begin, end) of the robots; every fifth round robot begin + 1 sees a ray less
      const int begin = static_cast<int>(draw.below(kRobots));
      const int end = begin + 1 + static_cast<int>(draw.below(kRobots - begin));
      const int shortOne = round % 5 == 0 ? begin + 1 : -1;
      std::vector<RobotSensors> sensors;
      std::vector<RobotContext> contexts(static_cast<size_t>(end - begin));
      for (int i = begin; i < end; ++i) {
        sensors.push_back(RobotSensors{&hits[static_cast<size_t>(i) * rays],
                                       i == shortOne ? rays - 1 : rays, range});
        contexts[static_cast<size_t>(i - begin)].robot = i;
        contexts[static_cast<size_t>(i - begin)].rng = &ranged[static_cast<size_t>(i)];
      }
      std::vector<Actuators> got(static_cast<size_t>(end - begin));
      plugin_->controlRange(begin, end, sensors.data(), got.data(), contexts.data());
      for (int i = begin; i < end; ++i) {
        RobotContext ctx;
        ctx.robot = i;
        ctx.rng = &alone[static_cast<size_t>(i)];
        Actuators want;
        controllers[static_cast<size_t>(i)]->control(sensors[static_cast<size_t>(i - begin)],
                                                     want, ctx);
        const Actuators& have = got[static_cast<size_t>(i - begin)];
        ASSERT_EQ(std::memcmp(&have.translation, &want.translation, sizeof(float)), 0)
            << layout << " round " << round << " robot " << i;
        ASSERT_EQ(std::memcmp(&have.rotation, &want.rotation, sizeof(float)), 0)
            << layout << " round " << round << " robot " << i << ": " << have.rotation << " vs "
            << want.rotation;
        differentTurns += have.rotation != got[0].rotation ? 1 : 0;
      }
    }
    // the streams stayed in step: as many draws ranged as alone
    for (int i = 0; i < kRobots; ++i)
      EXPECT_EQ(ranged[static_cast<size_t>(i)].next(), alone[static_cast<size_t>(i)].next());
    // (and the robots were not all steered alike)
    EXPECT_GT(differentTurns, 1000) << layout;
  }
}

TEST_F(WanderTest, NoiseJittersTheHeadingWithinTheLimit) {
  make("gWanderNoiseDeg = 5\ngWanderSpeed = 0.5\n");
  const float first = step().rotation;
  const Actuators second = step();
  EXPECT_NE(first, second.rotation);
  EXPECT_LE(std::abs(second.rotation), world_.maxRotationDeg);
  EXPECT_FLOAT_EQ(second.translation, 0.5f * world_.maxTranslation);
}

TEST_F(WanderTest, LogsTokensPerEpochAndTotals) {
  make(kQuiet);
  StillWorld world(world_, output_, 100);
  plugin_->onConsume(Consumption{0, 0, 5, 625, 10});
  plugin_->onConsume(Consumption{0, 1, 6, -400, 11});
  plugin_->onConsume(Consumption{0, 0, 7, 625, 12});
  world.iteration_ = 1000;
  plugin_->onEpoch(world, 1);
  world.iteration_ = 2000;
  plugin_->onEpoch(world, 2);
  plugin_->onEnd(world);

  std::ifstream csv(output_.dir() / "wander.csv");
  std::stringstream text;
  text << csv.rdbuf();
  EXPECT_EQ(text.str(),
            "epoch,iteration,positive,negative,type0,type1\n"
            "1,1000,2,1,2,1\n"
            "2,2000,0,0,0,0\n");
  EXPECT_EQ(output_.results.at("wanderTokensCollected"), 3.0);
  ASSERT_TRUE(output_.results.at("wanderPositiveRatio").has_value());
  EXPECT_DOUBLE_EQ(*output_.results.at("wanderPositiveRatio"), 2.0 / 3.0);
}

TEST_F(WanderTest, NoCsvWhenSwitchedOff) {
  make("gWanderCsv = false\n");
  StillWorld world(world_, output_, 100);
  plugin_->onEpoch(world, 1);
  plugin_->onEnd(world);
  EXPECT_FALSE(fs::exists(output_.dir() / "wander.csv"));
  EXPECT_FALSE(output_.results.at("wanderPositiveRatio").has_value());
}

}  // namespace
}  // namespace swarmsim
