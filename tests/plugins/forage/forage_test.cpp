// the forage plugin, loaded as the engine loads it (dlopen of the built forage.so): the
// controller's rule on hand-made readings, the plugin's checks of its world, and whole runs
// of config/forage.properties (deliveries, forage.csv, an early stop, 1 and 2 threads).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plugin/plugin_registry.h"
#include "plugin_test_support.h"
#include "sim/core_keys.h"
#include "sim/experiment.h"
#include "swarmsim/config.h"
#include "swarmsim/plugin.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() /
             ("swarmsim-forage-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

using testing::ScratchRunOutput;

// a still world for onStart: one robot, a floor whose zone 1 is the disc of radius 50 px
// around (300, 200)
class NestWorld : public testing::StillWorld {
 public:
  using StillWorld::StillWorld;
  int groundZoneAt(float x, float y) const override {
    const float dx = x - 300, dy = y - 200;
    return dx * dx + dy * dy < 50 * 50 ? 1 : 0;
  }
};

// the plugin from forage.so with the properties TEXT (and the engine's keys), in a 400 x 400
// world with two rays, straight ahead and to the right (90 degrees), both from the centre
class ForageTest : public ::testing::Test {
 protected:
  void make(const std::string& text = "gCarriedTokenTypes = 0\ngGroundPalette = ffffff=0;"
                                      "f0c870=1\ngGroundImageFilename = floor.png\n") {
    Schema schema;
    schema.add(coreKeys());
    schema.add(info_.descriptor->keys());
    config_ = validate(schema, parsePropertiesText("gController = forage\n"
                                                   "gEnvironmentImageFilename = a.png\n" + text,
                                                   "test.properties", "."));
    world_ = worldParamsFrom(config_);
    world_.width = world_.height = 400;
    world_.rays = {{0, 0, 0}, {0, 0, 90}};
    plugin_ = info_.descriptor->create(PluginEnv{config_, world_, 42, output_});
    controller_ = plugin_->makeController(0);
    NestWorld nest(world_, output_);
    plugin_->onStart(nest);
  }
  // one control step of robot 0 at (X, Y) facing HEADING with these readings
  Actuators step(float x, float y, float heading, int zone = 0, int carrying = -1) {
    RobotSensors sensors{hits_, 2, world_.sensorRange, 0xFFFFFF, zone, carrying};
    RobotContext ctx{0, 0, &rng_, &energy_, &status_, x, y, heading};
    Actuators out;
    controller_->control(sensors, out, ctx);
    return out;
  }

  PluginInfo info_ = openPlugin(fs::path(SWARMSIM_PLUGIN_DIR) / "forage.so");
  ScratchRunOutput output_{"forage-unit"};
  Config config_;
  WorldParams world_;
  std::unique_ptr<Plugin> plugin_;
  std::unique_ptr<Controller> controller_;
  RayHit hits_[2] = {{196, HitKind::Nothing, -1, -1}, {196, HitKind::Nothing, -1, -1}};
  Rng rng_{3};
  double energy_ = 0;
  RobotStatus status_ = RobotStatus::Active;
};

TEST_F(ForageTest, FindsTheNestsCentreOnTheFloor) {
  make();
  // the mean of the pixel centres of a disc around (300, 200): (300, 200), by symmetry
  EXPECT_EQ(output_.results["forageNestX"], 300.0);
  EXPECT_EQ(output_.results["forageNestY"], 200.0);
}

TEST_F(ForageTest, EmptyHandedItSweepsAndAsksToPickUp) {
  make();
  const Actuators out = step(100, 100, 0);
  EXPECT_EQ(out.grip, Grip::PickUp);
  EXPECT_FLOAT_EQ(out.translation, 2.0f);
  // a random turn within +-gForageCruiseTurnDeg (10 degrees), from the robot's own stream
  EXPECT_GE(out.rotation, -10.0f);
  EXPECT_LE(out.rotation, 10.0f);
  EXPECT_NE(out.rotation, 0.0f);
  // zero-mean: over 400 steps both ways, the mean near 0 (sd of a uniform +-10: 5.77, so the
  // mean's sd is 0.29)
  double sum = 0;
  float lowest = 0, highest = 0;
  for (int k = 0; k < 400; ++k) {
    const float turn = step(100, 100, 0).rotation;
    sum += turn;
    lowest = std::min(lowest, turn);
    highest = std::max(highest, turn);
  }
  EXPECT_NEAR(sum / 400, 0.0, 1.5);
  EXPECT_LT(lowest, -8.0f);
  EXPECT_GT(highest, 8.0f);
}

TEST_F(ForageTest, SteersToTheTokenARaySees) {
  make();
  // a token 50 px to the right: at bearing atan2(50, 50 cos 90) = 90 degrees
  hits_[1] = RayHit{50, HitKind::Token, 0, 7};
  const Actuators out = step(100, 100, 0);
  EXPECT_EQ(out.grip, Grip::PickUp);
  EXPECT_NEAR(out.rotation, 90.0f, 1e-3f);
}

TEST_F(ForageTest, CarryingItHomesToTheNestAndDropsDeepInside) {
  make();
  // at (100, 200) facing +y (90): the nest at bearing 0, a turn of -90
  const Actuators home = step(100, 200, 90, 0, 5);
  EXPECT_EQ(home.grip, Grip::Keep);
  EXPECT_NEAR(home.rotation, -90.0f, 1e-3f);
  // in the nest zone: it drives on, and drops on the 12th step in a row (gForageDropDepth)
  for (int k = 1; k < 12; ++k) EXPECT_EQ(step(260, 200, 0, 1, 5).grip, Grip::Keep) << k;
  EXPECT_EQ(step(262, 200, 0, 1, 5).grip, Grip::Drop);
}

TEST_F(ForageTest, EmptyHandedInTheNestItHeadsOut) {
  make();
  // at (300, 160), above the centre, facing +x: out is -y (bearing -90), a turn of -90
  const Actuators out = step(300, 160, 0, 1);
  EXPECT_EQ(out.grip, Grip::Keep);
  EXPECT_NEAR(out.rotation, -90.0f, 1e-3f);
}

TEST_F(ForageTest, AnObstacleAheadIsAvoidedForAWhile) {
  make();
  // a wall 10 px straight ahead (< gForageAvoidDistance 30): stop and turn the full 30
  hits_[0] = RayHit{10, HitKind::Wall, -1, -1};
  const Actuators blocked = step(100, 100, 0, 0, 5);
  EXPECT_FLOAT_EQ(blocked.translation, 0.0f);
  EXPECT_FLOAT_EQ(std::fabs(blocked.rotation), 30.0f);
  // clear again: straight on, not back towards the nest at once
  hits_[0] = RayHit{196, HitKind::Nothing, -1, -1};
  const Actuators after = step(100, 100, 90, 0, 5);
  EXPECT_FLOAT_EQ(after.translation, 2.0f);
  EXPECT_FLOAT_EQ(after.rotation, 0.0f);
}

TEST_F(ForageTest, RefusesAWorldWithoutANestOrCarriedTokens) {
  try {
    make("gCarriedTokenTypes = 0\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "key 'gForageNestZone': zone 1 is not in gGroundPalette (set at default)"),
              std::string::npos)
        << e.what();
  }
  try {
    make("gGroundPalette = ffffff=0;f0c870=1\ngGroundImageFilename = floor.png\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("forage needs token type 0 carried"), std::string::npos)
        << e.what();
  }
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// config/forage.properties for ITERATIONS, without snapshots, into OUT, with more settings
int runForage(const fs::path& out, int64_t iterations, std::vector<std::string> set = {}) {
  RunRequest request;
  request.properties = SWARMSIM_SOURCE_DIR "/config/forage.properties";
  request.overrides = std::move(set);
  request.overrides.push_back("gSnapshots=false");
  request.overrides.push_back("gMaxIt=" + std::to_string(iterations));
  request.outDir = out;
  request.quiet = true;
  request.logLevel = LogLevel::Error;
  return runExperiment(request, PluginRegistry({SWARMSIM_PLUGIN_DIR}));
}

TEST(ForageRun, DeliversTokensAndLogsThemPerEpochTheSameAtOneAndTwoThreads) {
  TempDir dir("run");
  ASSERT_EQ(runForage(dir.path / "one", 1500), 0);
  ASSERT_EQ(runForage(dir.path / "two", 1500, {"gThreads=2"}), 0);
  const std::string json = slurp(dir.path / "one" / "run.json");
  EXPECT_NE(json.find("\"status\": \"complete\""), std::string::npos);
  EXPECT_NE(json.find("\"stopped_by\": null"), std::string::npos);
  // three epochs of 500 iterations; some tokens delivered in the first already
  const std::string csv = slurp(dir.path / "one" / "forage.csv");
  std::istringstream lines(csv);
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header, "epoch,iteration,delivered,total,carried");
  EXPECT_EQ(first.rfind("1,499,", 0), 0u) << first;
  EXPECT_GT(std::stoi(first.substr(6)), 0) << first;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  // the same run at two threads: the same log, the same state
  EXPECT_EQ(csv, slurp(dir.path / "two" / "forage.csv"));
  const auto hash = [](const std::string& j) { return j.substr(j.find("\"state_hash\""), 32); };
  EXPECT_EQ(hash(json), hash(slurp(dir.path / "two" / "run.json")));
}

TEST(ForageRun, ALargeSwarmCarriesTheSameAtOneAndTwoThreads) {
  // 300 robots (over 256: on two threads their moves, token claims and grid moves go by
  // ranges, the carrying after them on one thread)
  TempDir dir("large");
  const std::vector<std::string> large = {"gInitialNumberOfRobots=300", "gTokenCount=300"};
  std::vector<std::string> two = large;
  two.push_back("gThreads=2");
  ASSERT_EQ(runForage(dir.path / "one", 1000, large), 0);
  ASSERT_EQ(runForage(dir.path / "two", 1000, two), 0);
  const std::string csv = slurp(dir.path / "one" / "forage.csv");
  EXPECT_EQ(csv, slurp(dir.path / "two" / "forage.csv"));
  const std::string json = slurp(dir.path / "one" / "run.json");
  const std::string jsonTwo = slurp(dir.path / "two" / "run.json");
  const auto hash = [](const std::string& j) { return j.substr(j.find("\"state_hash\""), 32); };
  EXPECT_EQ(hash(json), hash(jsonTwo));
  // (the first of the thread trials runs on both threads)
  const size_t at = jsonTwo.find("\"steps_on_all_threads\": ");
  ASSERT_NE(at, std::string::npos) << jsonTwo;
  EXPECT_GE(std::stoi(jsonTwo.substr(at + 24)), 24) << jsonTwo;
}

TEST(ForageRun, StopsOnceEnoughWereDelivered) {
  TempDir dir("stop");
  ASSERT_EQ(runForage(dir.path / "out", 4000, {"gForageStopAfter=5"}), 0);
  const std::string json = slurp(dir.path / "out" / "run.json");
  EXPECT_NE(json.find("\"status\": \"complete\""), std::string::npos) << json;
  EXPECT_NE(json.find("tokens delivered (gForageStopAfter)\""), std::string::npos) << json;
  EXPECT_EQ(json.find("\"iterations_done\": 4000"), std::string::npos) << json;
}

TEST(ForageRun, OnlyATokenDroppedInTheNestIsADelivery) {
  // a token placed in the nest at the start is no delivery: the first needs a robot to pick
  // one up and drive gForageDropDepth (12) steps on the nest before it drops it, so a run
  // that stops at the first delivery does at least 13 iterations (it stopped after 1 when a
  // token lying in the nest counted)
  TempDir dir("first");
  ASSERT_EQ(runForage(dir.path / "out", 4000, {"gForageStopAfter=1"}), 0);
  const std::string json = slurp(dir.path / "out" / "run.json");
  const size_t at = json.find("\"iterations_done\": ");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_GE(std::stoi(json.substr(at + 19)), 13) << json;
  EXPECT_NE(json.find("\"stopped_by\": \"forage: 1 tokens delivered"), std::string::npos) << json;
}

}  // namespace
}  // namespace swarmsim
