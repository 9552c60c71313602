// the plugins' world edits (WorldView, plugin.h): tokens placed, moved, removed; value schedules
// and respawn delays; robots teleported and coloured; early stops; when edits are allowed.
// Numbers worked by hand: robot radius 16, token radius 4 (a token touches a robot below 20 px
// between centres), a 300 x 300 arena with a 10 px wall border.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "plugin/plugin_registry.h"
#include "sim/experiment.h"
#include "sim/run_directory.h"
#include "sim/simulation.h"
#include "swarmsim/config.h"
#include "../world/world_test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// (Grip is four bytes: Actuators has no padding, and a plugin's outputs compare bytewise, as
// the mEDEA_rf range tests do)
static_assert(sizeof(Actuators) == 12, "Actuators without padding");

// a plugin whose hooks are the test's lambdas; its robots drive straight at SPEED px per
// step (set between steps), turning by their own streams when TURN
struct Hooks {
  float speed = 0;
  bool turn = false;
  Grip grip = Grip::Keep;
  std::function<void(WorldView&)> start, step;
  std::function<void(const Consumption&)> consume;
  std::function<void(const CarryEvent&)> carry;
};
Hooks* gHooks = nullptr;  // (the descriptor's create() has no other way in)

class StraightController : public Controller {
 public:
  explicit StraightController(const Hooks& hooks) : hooks_(hooks) {}
  void control(const RobotSensors&, Actuators& out, RobotContext& ctx) override {
    out.translation = hooks_.speed;
    out.rotation = hooks_.turn ? static_cast<float>(ctx.rng->uniform(-20, 20)) : 0.0f;
    out.grip = hooks_.grip;
  }
  void onCarry(const CarryEvent& event, RobotContext& ctx) override {
    // (the controller hears of it too, with its own robot's context)
    EXPECT_EQ(event.robot, ctx.robot);
  }

 private:
  const Hooks& hooks_;
};

// every token off the floor, waiting for placeToken
void clearTokens(WorldView& w) {
  for (int k = 0; k < w.tokenCount(); ++k) {
    if (w.tokenAlive()[k]) w.removeToken(k, -1);
  }
}

class HookPlugin : public Plugin {
 public:
  explicit HookPlugin(const PluginEnv&) : hooks_(*gHooks) {}
  std::unique_ptr<Controller> makeController(int) override {
    return std::make_unique<StraightController>(hooks_);
  }
  void onStart(WorldView& w) override {
    if (hooks_.start) hooks_.start(w);
  }
  void onStep(WorldView& w) override {
    if (hooks_.step) hooks_.step(w);
  }
  void onConsume(const Consumption& c) override {
    if (hooks_.consume) hooks_.consume(c);
  }
  void onCarry(const CarryEvent& c) override {
    if (hooks_.carry) hooks_.carry(c);
  }

 private:
  Hooks& hooks_;
};

std::vector<KeyDecl> noKeys() { return {}; }

const PluginDescriptor kHookPlugin{
    kPluginApiVersion, "hooks", "the test's hooks", &noKeys,
    [](const PluginEnv& env) -> std::unique_ptr<Plugin> {
      return std::make_unique<HookPlugin>(env);
    }};

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("swarmsim-hooks-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

// a simulation of ROBOTS robots and TOKENS tokens of one type in the 300 px square
struct HookSim {
  HookSim(Hooks hooks, int robots, int tokens, int threads = 1, std::vector<RaySpec> rays = {},
          bool carried = false)
      : hooks_(std::move(hooks)), params(test::smallParams(300, robots, tokens)) {
    params.tokenTypes = 1;
    if (carried) params.carryable = {1};
    params.threads = threads;
    if (!rays.empty()) params.rays = std::move(rays);
    gHooks = &hooks_;
    sim = std::make_unique<Simulation>(config, params, arena, kHookPlugin, out);
  }
  Hooks hooks_;
  WorldParams params;
  Arena arena = test::walledSquare(300, 10);
  Config config = validate(Schema{}, parsePropertiesText("", "test.properties", "."));
  TempDir dir;
  RunDirectory out{dir.path};
  std::unique_ptr<Simulation> sim;
};

// the message of the WorldEditError F throws ("" when none)
std::string editError(const std::function<void()>& f) {
  try {
    f();
  } catch (const WorldEditError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldHooks, TokensGoOnlyWhereTheyFit) {
  // robot 0 at (100, 100); token 0 taken off the floor, then put back at chosen places
  Hooks h;
  std::vector<std::string> errors;
  h.start = [&](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(0, 100, 100, 0);
    for (const auto& spot : {std::pair{5.0f, 50.0f},     // in the 10 px border wall
                             std::pair{12.0f, 50.0f},    // 2 px from the wall: the disc overlaps it
                             std::pair{-20.0f, 50.0f},   // outside the arena
                             std::pair{119.0f, 100.0f},  // 19 px from the robot: under its body
                             std::pair{100.0f, 100.0f}}) {
      // (a copy: clang 14 cannot capture a structured binding)
      const float x = spot.first, y = spot.second;
      errors.push_back(editError([&] { w.placeToken(0, x, y); }));
    }
    w.placeToken(0, 121, 100);  // 21 px from the robot: fits
  };
  HookSim s(h, 1, 2);
  s.sim->start();
  ASSERT_EQ(errors.size(), 5u);
  for (const std::string& e : errors) {
    EXPECT_NE(e.find("placeToken: token 0 cannot go to"), std::string::npos) << e;
  }
  EXPECT_NE(errors[0].find("(5, 50): outside the arena, on a wall"), std::string::npos);
  const TokenArrays& t = s.sim->world().tokens();
  EXPECT_EQ(t.alive[0], 1);
  EXPECT_EQ(t.x[0], 121.0f);
  EXPECT_EQ(t.y[0], 100.0f);
  // a token on another token: 7 px between centres (< 8) refused, 8 px fits
  EXPECT_FALSE(s.sim->tokenFits(128, 100, -1));
  EXPECT_TRUE(s.sim->tokenFits(129, 100, -1));
  // (moving token 0 a little does not collide with itself)
  EXPECT_TRUE(s.sim->tokenFits(122, 100, 0));
}

TEST(WorldHooks, WrongIndicesAndStatesAreRefused) {
  Hooks h;
  std::vector<std::string> e;
  h.start = [&](WorldView& w) {
    e.push_back(editError([&] { w.placeToken(2, 150, 150); }));
    e.push_back(editError([&] { w.placeToken(0, 150, 150); }));
    e.push_back(editError([&] { w.removeToken(0, 0); }));
    w.removeToken(0, -1);
    e.push_back(editError([&] { w.moveToken(0, 150, 150); }));
    e.push_back(editError([&] { w.removeToken(0, -1); }));
    e.push_back(editError([&] { w.setTokenValue(1, 3); }));
    e.push_back(editError([&] { w.setRespawnDelay(0, 0); }));
    e.push_back(editError([&] { w.teleportRobot(3, 150, 150, 0); }));
    e.push_back(editError([&] { w.setRobotColour(0, 0x1000000); }));
    e.push_back(editError([&] { w.stopRun("two\nlines"); }));
  };
  HookSim s(h, 1, 2);
  s.sim->start();
  const std::vector<std::string> want = {
      "placeToken: no token 2 (tokens 0-1)",
      "placeToken: token 0 is on the floor already (moveToken moves it)",
      "removeToken: respawnAfter 0: expected at least 1, or -1 for never",
      "moveToken: token 0 is not on the floor (placeToken puts it there)",
      "removeToken: token 0 is not on the floor",
      "setTokenValue: no token type 1 (types 0-0)",
      "setRespawnDelay: type 0: delay 0: expected at least 1, or -1 for never",
      "teleportRobot: no robot 3 (robots 0-0)",
      "setRobotColour: robot 0: colour 16777216 is not 0xRRGGBB",
      "stopRun: the reason must be one line, not empty"};
  EXPECT_EQ(e, want);
}

TEST(WorldHooks, EditsOutsideTheObservePhaseAreRefused) {
  Hooks h;
  std::string fromConsume;
  WorldView* view = nullptr;
  h.start = [&](WorldView& w) {
    view = &w;
    clearTokens(w);
    w.teleportRobot(0, 100, 100, 0);
    w.placeToken(0, 121, 100);  // 21 px ahead: after the first move (2 px) 19, touching
    w.placeToken(1, 200, 200);
  };
  h.speed = 2;
  h.consume = [&](const Consumption&) {
    fromConsume = editError([&] { view->moveToken(1, 200, 200); });
  };
  HookSim s(h, 1, 2);
  s.sim->start();
  s.sim->step();
  EXPECT_EQ(fromConsume, "moveToken: the world is edited from onStart, onStep and onEpoch only");
  EXPECT_EQ(editError([&] { s.sim->stopRun("now"); }),
            "stopRun: the world is edited from onStart, onStep and onEpoch only");
}

TEST(WorldHooks, ARemovedTokenIsNeverSeenByARay) {
  // robot 0 at (100, 100) facing +x, one ray straight ahead from the centre; token 0 at
  // (150, 100): the ray meets its disc at 150 - 4 - 100 = 46 px
  Hooks h;
  int64_t removeAt = -1;
  h.start = [](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(0, 100, 100, 0);
    w.placeToken(0, 150, 100);
  };
  h.step = [&](WorldView& w) {
    if (w.iteration() == removeAt) w.removeToken(0, -1);
  };
  HookSim s(h, 1, 2, 1, {{0, 0, 0}});
  s.sim->start();
  s.sim->step();
  const RayHit seen = s.sim->world().robots().hits[0];
  EXPECT_EQ(seen.kind, HitKind::Token);
  EXPECT_EQ(seen.index, 0);
  EXPECT_FLOAT_EQ(seen.distance, 46.0f);
  // removed in the observe phase of iteration 1: the sense of 2 sees the wall, 300 - 10 - 100
  removeAt = 1;
  s.sim->step();
  s.sim->step();
  const RayHit after = s.sim->world().robots().hits[0];
  EXPECT_EQ(after.kind, HitKind::Wall);
  EXPECT_FLOAT_EQ(after.distance, 190.0f);
  EXPECT_EQ(s.sim->activeTokens(0), 0);
}

TEST(WorldHooks, AValueScheduleSwitchesAtTheIterationAfterItIsSet) {
  // the robot drives +x at 2 px per step; after every consumption the plugin puts the token
  // back 21 px ahead of it (fits: 21 > 20), and the next move (19 px) consumes it. The value
  // set in the observe phase of iteration 4 counts from the consumption of iteration 5
  Hooks h;
  h.speed = 2;
  std::vector<std::pair<int64_t, double>> eaten;
  h.start = [](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(0, 50, 150, 0);
    w.setRespawnDelay(0, -1);
    w.placeToken(0, 71, 150);
  };
  h.step = [](WorldView& w) {
    if (w.iteration() == 4) w.setTokenValue(0, 7.5);
    if (!w.tokenAlive()[0]) w.placeToken(0, w.x()[0] + 21, w.y()[0]);
  };
  h.consume = [&](const Consumption& c) { eaten.emplace_back(c.iteration, c.value); };
  HookSim s(h, 1, 1);
  s.sim->start();
  for (int i = 0; i < 8; ++i) s.sim->step();
  const std::vector<std::pair<int64_t, double>> want = {
      {0, 625}, {1, 625}, {2, 625}, {3, 625}, {4, 625}, {5, 7.5}, {6, 7.5}, {7, 7.5}};
  EXPECT_EQ(eaten, want);
  EXPECT_DOUBLE_EQ(s.sim->world().robots().energy[0], 5 * 625 + 3 * 7.5);
  EXPECT_DOUBLE_EQ(s.sim->tokenValue(0), 7.5);
}

TEST(WorldHooks, RespawnDelaysAreThePluginsPerType) {
  // consumed at iteration 0 with a delay of 3: placed in the respawn phase of 2 (due at 3),
  // on the floor from the observe phase of 2. Removed by the plugin at iteration 4 with 2: due
  // at 4 + 1 + 2 = 7, back in the observe phase of 6. The robot stops after its first move
  Hooks h;
  h.speed = 2;
  std::vector<int> alive;
  h.start = [](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(0, 50, 150, 90);  // facing +y
    w.setRespawnDelay(0, 3);
    w.placeToken(0, 50, 171);
  };
  h.step = [&](WorldView& w) {
    gHooks->speed = 0;
    alive.push_back(w.tokenAlive()[0]);
    if (w.iteration() == 4) w.removeToken(0, 2);
  };
  HookSim s(h, 1, 1);
  s.sim->start();
  for (int i = 0; i < 8; ++i) s.sim->step();
  EXPECT_EQ(alive, (std::vector<int>{0, 0, 1, 1, 1, 0, 1, 1}));
}

TEST(WorldHooks, TeleportIsCheckedAgainstWallsAndRobots) {
  Hooks h;
  std::vector<std::string> e;
  h.start = [&](WorldView& w) {
    clearTokens(w);
    // (out of each other's way first, wherever they were placed)
    w.teleportRobot(w.robotFits(0, 250, 50) ? 0 : 1, 250, 50, 0);
    w.teleportRobot(w.robotFits(1, 250, 250) ? 1 : 0, 250, 250, 0);
    w.teleportRobot(0, 100, 100, 0);
    e.push_back(editError([&] { w.teleportRobot(1, 131, 100, 0); }));  // 31 px: overlaps
    e.push_back(editError([&] { w.teleportRobot(1, 25, 150, 0); }));   // 15 px from the wall
    w.teleportRobot(1, 132, 100, -90);                                 // 32 px: touches only
  };
  HookSim s(h, 2, 1);
  s.sim->start();
  EXPECT_EQ(e[0],
            "teleportRobot: robot 1 cannot go to (131, 100): outside the arena, on a wall, or "
            "over another robot or a token");
  EXPECT_NE(e[1].find("(25, 150)"), std::string::npos);
  EXPECT_EQ(s.sim->x()[1], 132.0f);
  EXPECT_EQ(s.sim->headingDeg()[1], 270.0f);
  std::vector<int> near;
  s.sim->neighbors(0, 33, near);
  EXPECT_EQ(near, std::vector<int>{1});
  // robot 1's ray 3 of smallParams' four (-90 degrees from its heading 270: 180, towards -x)
  // from its centre meets robot 0's disc at 132 - 100 - 16 = 16 px
  s.sim->step();
  const RayHit& back = s.sim->world().robots().hits[1 * 4 + 3];
  EXPECT_EQ(back.kind, HitKind::Robot);
  EXPECT_EQ(back.index, 0);
  EXPECT_NEAR(back.distance, 16.0f, 1e-3f);
}

TEST(WorldHooks, ColoursAndEarlyStops) {
  Hooks h;
  h.step = [](WorldView& w) {
    if (w.iteration() == 2) w.setRobotColour(1, 0x123456);
    if (w.iteration() == 3) w.stopRun("enough at 3");
    if (w.iteration() == 4) w.stopRun("a second reason does not count");
  };
  HookSim s(h, 2, 1);
  s.sim->start();
  for (int i = 0; i < 5 && !s.sim->stopRequested(); ++i) s.sim->step();
  EXPECT_EQ(s.sim->iteration(), 4);  // iterations 0-3 done
  EXPECT_EQ(s.sim->stopReason(), "enough at 3");
  EXPECT_EQ(s.sim->robotColour()[0], kRobotDefaultColour);
  EXPECT_EQ(s.sim->robotColour()[1], 0x123456u);
  RunRecord record;
  record.status = "complete";
  record.stoppedBy = s.sim->stopReason();
  EXPECT_NE(runRecordJson(record).find("\"stopped_by\": \"enough at 3\""), std::string::npos);
  EXPECT_NE(runRecordJson(RunRecord{}).find("\"stopped_by\": null"), std::string::npos);
}

TEST(WorldHooks, ACarriedTokenMovesWithItsRobotHiddenFromRaysAndIsDroppedBehindIt) {
  // robot 0 at (100, 150) facing +x picks up token 0 at (121, 150): after its first move to
  // (102, 150) it is 19 px away, touching. Robot 1 at (160, 150) faces it (heading 180) with
  // one ray ahead from its centre: it sees the token at 160 - 121 - 4 = 35 px, then, the token
  // carried and itself moved to (158, 150), robot 0's body at 158 - 102 - 16 = 40 px (both
  // stand still from iteration 1 on). Asked at iteration 3, robot 0 drops
  // it 16 + 4 + 1 = 21 px behind its centre: at (81, 150)
  Hooks h;
  h.speed = 2;
  h.grip = Grip::PickUp;
  std::vector<CarryEvent> events;
  std::vector<RayHit> seen;
  h.start = [](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(w.robotFits(0, 250, 50) ? 0 : 1, 250, 50, 0);
    w.teleportRobot(w.robotFits(1, 250, 250) ? 1 : 0, 250, 250, 0);
    w.teleportRobot(0, 100, 150, 0);
    w.teleportRobot(1, 160, 150, 180);
    w.placeToken(0, 121, 150);
  };
  HookSim* sim = nullptr;
  h.step = [&](WorldView& w) {
    gHooks->speed = 0;
    seen.push_back(sim->sim->world().robots().hits[1]);
    if (w.iteration() == 2) gHooks->grip = Grip::Drop;
  };
  h.carry = [&](const CarryEvent& c) { events.push_back(c); };
  HookSim s(h, 2, 1, 1, {{0, 0, 0}}, true);
  sim = &s;
  s.sim->start();
  s.sim->step();
  // picked up at iteration 0, not consumed
  ASSERT_EQ(events.size(), 1u);
  EXPECT_TRUE(events[0].pickedUp);
  EXPECT_EQ(events[0].robot, 0);
  EXPECT_EQ(events[0].tokenIndex, 0);
  EXPECT_EQ(events[0].x, 121.0f);
  EXPECT_EQ(events[0].iteration, 0);
  EXPECT_EQ(s.sim->world().robots().energy[0], 0.0);
  EXPECT_EQ(s.sim->tokenAlive()[0], 0);
  EXPECT_EQ(s.sim->tokenCarrier()[0], 0);
  EXPECT_EQ(s.sim->robotCarrying()[0], 0);
  EXPECT_EQ(s.sim->tokenX()[0], 102.0f);
  EXPECT_EQ(s.sim->activeTokens(0), 0);
  for (int i = 0; i < 3; ++i) s.sim->step();
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[0].kind, HitKind::Token);
  EXPECT_FLOAT_EQ(seen[0].distance, 35.0f);
  EXPECT_EQ(seen[1].kind, HitKind::Robot);
  EXPECT_NEAR(seen[1].distance, 40.0f, 1e-3f);
  // dropped at iteration 3, behind the robot; the robot holds nothing
  ASSERT_EQ(events.size(), 2u);
  EXPECT_FALSE(events[1].pickedUp);
  EXPECT_EQ(events[1].iteration, 3);
  EXPECT_FLOAT_EQ(events[1].x, 81.0f);
  EXPECT_FLOAT_EQ(events[1].y, 150.0f);
  EXPECT_EQ(s.sim->tokenAlive()[0], 1);
  EXPECT_EQ(s.sim->tokenCarrier()[0], -1);
  EXPECT_EQ(s.sim->robotCarrying()[0], -1);
  EXPECT_EQ(s.sim->activeTokens(0), 1);
}

TEST(WorldHooks, ATokenTouchedByTwoRobotsGoesToTheNearer) {
  // token 0 at (150, 150); robot 0 comes from the left to 19 px of it, robot 1 from the right
  // to 18 px: robot 1 takes it, robot 0 nothing
  Hooks h;
  h.grip = Grip::PickUp;
  std::vector<CarryEvent> events;
  h.start = [](WorldView& w) {
    clearTokens(w);
    w.teleportRobot(w.robotFits(0, 250, 50) ? 0 : 1, 250, 50, 0);
    w.teleportRobot(w.robotFits(1, 250, 250) ? 1 : 0, 250, 250, 0);
    w.teleportRobot(0, 129, 150, 0);
    w.teleportRobot(1, 170, 150, 180);
    w.placeToken(0, 150, 150);
  };
  h.speed = 2;  // robot 0 to (131, 150), robot 1 to (168, 150)
  h.carry = [&](const CarryEvent& c) { events.push_back(c); };
  HookSim s(h, 2, 1, 1, {}, true);
  s.sim->start();
  s.sim->step();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 1);
  EXPECT_EQ(s.sim->robotCarrying()[0], -1);
  EXPECT_EQ(s.sim->robotCarrying()[1], 0);
}

TEST(WorldHooks, AnUncaughtRefusedEditFailsTheRun) {
  // the real bad_edit.so (tests/core/plugin/bad_edit_plugin.cpp) teleports robot 0 to
  // (-50, -50) at iteration 3 and lets the WorldEditError go: exit 1, run.json failed
  TempDir dir;
  RunRequest request;
  request.properties = SWARMSIM_SOURCE_DIR "/tests/scenarios/common/tiny.properties";
  request.overrides = {"gController=bad_edit", "gSnapshots=false"};
  request.outDir = dir.path / "run";
  request.quiet = true;
  request.logLevel = LogLevel::Error;
  EXPECT_EQ(runExperiment(request, PluginRegistry({SWARMSIM_TEST_PLUGIN_DIR})), 1);
  std::ifstream in(request.outDir / "run.json");
  std::stringstream json;
  json << in.rdbuf();
  EXPECT_NE(json.str().find("\"status\": \"failed\""), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"error\": \"plugin 'bad_edit' at iteration 3: teleportRobot: robot "
                            "0 cannot go to (-50, -50): outside the arena"),
            std::string::npos)
      << json.str();
  EXPECT_NE(json.str().find("\"iterations_done\": 3"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"stopped_by\": null"), std::string::npos) << json.str();
}

// a busy run: every step the plugin teleports one robot, moves a token, removes one, colours
uint64_t busyRun(int threads) {
  Hooks h;
  h.speed = 2;
  h.turn = true;
  auto rng = std::make_shared<Rng>(Rng::stream(3, StreamKind::PluginWorld, 0));
  h.step = [rng](WorldView& w) {
    const int64_t t = w.iteration();
    const int robot = static_cast<int>(t % w.robotCount());
    const float x = static_cast<float>(rng->uniform(30, 270));
    const float y = static_cast<float>(rng->uniform(30, 270));
    if (w.robotFits(robot, x, y)) w.teleportRobot(robot, x, y, static_cast<float>(t));
    const int token = static_cast<int>(t % w.tokenCount());
    if (w.tokenAlive()[token] && w.tokenFits(y, x, token)) w.moveToken(token, y, x);
    if (t % 7 == 0 && w.tokenAlive()[(token + 1) % w.tokenCount()])
      w.removeToken((token + 1) % w.tokenCount(), 5);
    if (t == 50) w.setTokenValue(0, -3);
    w.setRobotColour(robot, static_cast<uint32_t>(t) & 0xFFFFFF);
  };
  HookSim s(h, 12, 20, threads);
  s.sim->start();
  for (int i = 0; i < 400; ++i) s.sim->step();
  return s.sim->world().stateHash();
}

TEST(WorldHooks, RunsWithEditsAreTheSameAtOneAndTwoThreads) {
  const uint64_t one = busyRun(1);
  EXPECT_EQ(one, busyRun(2));
  EXPECT_EQ(one, busyRun(1));
}

}  // namespace
}  // namespace swarmsim
