// sense_ahead_test.cpp — on more than one thread the next iteration's sense runs beside the
// observe phase: the same run as on one thread, every reading the hooks and observers see the
// one of their iteration, and edits made by the hooks seen by the next sense.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "../world/world_test_util.h"
#include "arena/ground.h"
#include "sim/run_directory.h"
#include "sim/simulation.h"
#include "swarmsim/config.h"
#include "swarmsim/rng.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

// FNV-1a over BYTES, folded into HASH
uint64_t fold(uint64_t hash, const void* bytes, size_t size) {
  const auto* b = static_cast<const unsigned char*>(bytes);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ b[i]) * 0x100000001B3ull;
  return hash;
}

// a robot that steers by every one of its readings: its speed by the nearest hit, its turn by
// the kinds its rays see and the floor under it, so that a reading from the wrong iteration
// changes the run
class SteerByReadings : public Controller {
 public:
  void control(const RobotSensors& s, Actuators& out, RobotContext&) override {
    float nearest = s.range;
    unsigned kinds = s.groundColour & 0xFFu;
    for (int r = 0; r < s.count; ++r) {
      nearest = std::min(nearest, s[r].distance);
      kinds = kinds * 4u + static_cast<unsigned>(s[r].kind) + static_cast<unsigned>(s[r].index);
    }
    out.translation = 2.0f * nearest / s.range;
    out.rotation = static_cast<float>(kinds % 7u) * 5.0f - 15.0f;
  }
};

// its plugin's hook edits the world on some iterations (EDITS), none on others
class EditingPlugin : public Plugin {
 public:
  explicit EditingPlugin(bool edits) : edits_(edits) {}
  std::unique_ptr<Controller> makeController(int) override {
    return std::make_unique<SteerByReadings>();
  }
  void onStep(WorldView& w) override {
    if (!edits_) return;
    const int64_t t = w.iteration();
    if (t % 5 == 0) {
      const int robot = static_cast<int>(t % w.robotCount());
      const float x = static_cast<float>(rng_.uniform(40, w.params().width - 40));
      const float y = static_cast<float>(rng_.uniform(40, w.params().height - 40));
      if (w.robotFits(robot, x, y)) w.teleportRobot(robot, x, y, static_cast<float>(3 * t));
    }
    const int token = static_cast<int>(t % w.tokenCount());
    if (t % 7 == 0 && w.tokenAlive()[token]) {
      const float x = static_cast<float>(rng_.uniform(40, w.params().width - 40));
      const float y = static_cast<float>(rng_.uniform(40, w.params().height - 40));
      if (w.tokenFits(x, y, token)) w.moveToken(token, x, y);
    }
    if (t % 11 == 0 && w.tokenAlive()[(token + 1) % w.tokenCount()]) {
      w.removeToken((token + 1) % w.tokenCount(), 3);
    }
  }

 private:
  bool edits_;
  Rng rng_ = Rng::stream(5, StreamKind::PluginWorld, 0);
};

bool gEdits = false;  // (the descriptor's create() has no other way in)

std::vector<KeyDecl> noKeys() {
  return {};
}

const PluginDescriptor kEditingPlugin{kPluginApiVersion, "editing",
                                      "steers by its readings, edits the world", &noKeys,
                                      [](const PluginEnv&) -> std::unique_ptr<Plugin> {
                                        return std::make_unique<EditingPlugin>(gEdits);
                                      }};

// an observer that folds every reading it can see (rays and floor) into one hash per hook
class ReadingsRecorder : public Observer {
 public:
  explicit ReadingsRecorder(const Simulation& sim) : sim_(sim) {}
  void onStep(WorldView&) override { record(); }
  void onEnd(WorldView&) override { record(); }
  std::vector<uint64_t> seen;

 private:
  void record() {
    const RobotArrays& r = sim_.world().robots();
    uint64_t h = 0xCBF29CE484222325ull;
    // (field by field: a RayHit's three bytes of padding are not a reading)
    for (const RayHit& hit : r.hits) {
      h = fold(h, &hit.distance, sizeof hit.distance);
      h = fold(h, &hit.kind, sizeof hit.kind);
      h = fold(h, &hit.type, sizeof hit.type);
      h = fold(h, &hit.index, sizeof hit.index);
    }
    h = fold(h, r.groundColour.data(), r.groundColour.size() * sizeof(uint32_t));
    h = fold(h, r.groundZone.data(), r.groundZone.size() * sizeof(int32_t));
    seen.push_back(h);
  }
  const Simulation& sim_;
};

struct Outcome {
  uint64_t state;
  std::vector<uint64_t> readings;
  int64_t sensedAhead;
  int64_t onAllThreads;
};

// every step on all threads (the sense ahead's tests), or switching between them and one
// as TRIALS say (with trials of one step in cycles of two, every step switches)
struct ThreadChoice {
  Simulation::ThreadUse use = Simulation::ThreadUse::All;
  ThreadTrials trials{};
};

// ROBOTS robots and 2 x TOKENS tokens in a walled SIZE px square with a striped floor, on
// THREADS threads for ITERATIONS iterations, sensing ahead as MODE says (always, by default:
// the hooks here are too light for Auto to choose it)
Outcome run(int size, int robots, int tokens, int threads, bool edits, int iterations,
            Simulation::SenseAhead mode = Simulation::SenseAhead::Always,
            ThreadChoice choice = {}) {
  WorldParams params = test::smallParams(size, robots, tokens);
  params.tokenTypes = 2;
  params.threads = threads;
  params.sensorRange = 120;
  const Arena arena = test::walledSquare(size, 10);
  std::vector<uint32_t> floor(static_cast<size_t>(size) * static_cast<size_t>(size));
  for (size_t i = 0; i < floor.size(); ++i) {
    floor[i] = (i % static_cast<size_t>(size)) / 40 % 2 ? 0x202020u : 0xF0F0F0u;
  }
  const Ground ground = Ground::fromPixels(size, size, std::move(floor), {}, "stripes");
  const Config config = validate(Schema{}, parsePropertiesText("", "test.properties", "."));
  const fs::path dir =
      fs::temp_directory_path() / ("swarmsim-sense-ahead-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Outcome out;
  {
    RunDirectory output(dir);
    gEdits = edits;
    Simulation sim(config, params, arena, kEditingPlugin, output);
    sim.setGround(&ground);
    sim.setSenseAhead(mode);
    sim.setThreadUse(choice.use, choice.trials);
    ReadingsRecorder recorder(sim);
    sim.addObserver(&recorder);
    sim.start();
    for (int i = 0; i < iterations; ++i) sim.step();
    sim.finish();
    out = Outcome{sim.world().stateHash(), recorder.seen, sim.stepsSensedAhead(),
                  sim.stepsOnAllThreads()};
  }
  fs::remove_all(dir);
  return out;
}

TEST(SenseAhead, ALargeSwarmSeesTheSameReadingsOnEveryThreadCount) {
  // (a swarm over 256 robots senses in bands of its cells, and then ahead)
  for (const bool edits : {false, true}) {
    const Outcome one = run(1400, 300, 200, 1, edits, 120);
    EXPECT_EQ(one.readings.size(), 121u);
    EXPECT_EQ(one.sensedAhead, 0);
    for (const int threads : {2, 3}) {
      const Outcome more = run(1400, 300, 200, threads, edits, 120);
      EXPECT_EQ(one.state, more.state) << threads << " threads, edits " << edits;
      EXPECT_EQ(one.readings, more.readings) << threads << " threads, edits " << edits;
      // every iteration but the first sensed ahead; with edits, those after an edit did not
      if (edits) {
        EXPECT_GT(more.sensedAhead, 0);
        EXPECT_LT(more.sensedAhead, 119);
      } else {
        EXPECT_EQ(more.sensedAhead, 119);
      }
    }
  }
}

TEST(SenseAhead, NeverAndAutoGiveTheSameRun) {
  // (Never: the bands as before; Auto: ahead or not by the hooks' time, step by step)
  for (const bool edits : {false, true}) {
    const Outcome one = run(1400, 300, 200, 1, edits, 80);
    for (const auto mode : {Simulation::SenseAhead::Never, Simulation::SenseAhead::Auto}) {
      const Outcome two = run(1400, 300, 200, 2, edits, 80, mode);
      EXPECT_EQ(one.state, two.state) << "edits " << edits;
      EXPECT_EQ(one.readings, two.readings) << "edits " << edits;
      if (mode == Simulation::SenseAhead::Never) {
        EXPECT_EQ(two.sensedAhead, 0);
      }
    }
  }
}

TEST(SenseAhead, ASmallSwarmSensesAndControlsInOnePass) {
  // (up to 256 robots each thread senses and controls its own robots: nothing ahead)
  for (const bool edits : {false, true}) {
    const Outcome one = run(400, 20, 30, 1, edits, 200);
    const Outcome two = run(400, 20, 30, 2, edits, 200);
    EXPECT_EQ(one.state, two.state) << "edits " << edits;
    EXPECT_EQ(one.readings, two.readings) << "edits " << edits;
    EXPECT_EQ(two.sensedAhead, 0);
  }
}

TEST(SenseAhead, StepsSwitchingBetweenThreadsAndOneGiveTheSameRun) {
  // (thread_use.h's trials of one step in cycles of two: the way switches every step, so a
  // step sensed ahead on the workers is followed by one on this thread alone and back; a
  // large swarm, sensing ahead, and a small one, sensing and controlling in one pass)
  const ThreadChoice everyStep{Simulation::ThreadUse::Auto, ThreadTrials{2, 1, 0, 0.0}};
  for (const bool edits : {false, true}) {
    for (const auto& [size, robots, tokens] : {std::tuple{1400, 300, 200}, {400, 20, 30}}) {
      const Outcome one = run(size, robots, tokens, 1, edits, 120);
      const Outcome two =
          run(size, robots, tokens, 2, edits, 120, Simulation::SenseAhead::Always, everyStep);
      EXPECT_EQ(one.state, two.state) << robots << " robots, edits " << edits;
      EXPECT_EQ(one.readings, two.readings) << robots << " robots, edits " << edits;
      EXPECT_EQ(one.onAllThreads, 0);
      EXPECT_EQ(two.onAllThreads, 60);  // (one step of each two, whichever way holds)
      if (robots > 256 && !edits) {
        EXPECT_GT(two.sensedAhead, 0);
      }
    }
  }
}

TEST(SenseAhead, TheEditsChangeTheRun) {
  // (else the edited runs above would prove nothing about edits seen by the next sense)
  EXPECT_NE(run(1400, 300, 200, 2, false, 60).state, run(1400, 300, 200, 2, true, 60).state);
}

}  // namespace
}  // namespace swarmsim
