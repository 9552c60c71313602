// whole runs with the real wander plugin: determinism across seeds and thread counts.
#include "sim/simulation.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "plugin/plugin_registry.h"
#include "sim/experiment.h"
#include "sim/run_directory.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("swarmsim-sim-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() {
    static int c = 0;
    return c;
  }
};

// the state hash after ITERATIONS of config/wander.properties with these overrides
uint64_t runWander(int64_t iterations, std::vector<std::string> overrides) {
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  overrides.push_back("gSnapshots=false");
  overrides.push_back("gMaxIt=" + std::to_string(iterations));
  const Experiment e =
      loadExperiment(SWARMSIM_SOURCE_DIR "/config/wander.properties", overrides, registry);
  const Arena arena = Arena::load(e.params.environmentImage, e.params.width, e.params.height);
  TempDir dir;
  RunDirectory out(dir.path);
  Simulation sim(e.config, e.params, arena, *e.plugin.descriptor, out);
  sim.start();
  for (int64_t i = 0; i < iterations; ++i) sim.step();
  sim.finish();
  EXPECT_EQ(sim.iteration(), iterations);
  return sim.world().stateHash();
}

// a wander simulation of config/wander.properties without snapshots or CSV, ready to start
struct WanderSim {
  explicit WanderSim(int robotCount = 100) : robots(robotCount) {}
  int robots;
  PluginRegistry registry{{SWARMSIM_PLUGIN_DIR}};
  Experiment experiment = loadExperiment(
      SWARMSIM_SOURCE_DIR "/config/wander.properties",
      {"gSnapshots=false", "gWanderCsv=false", "gInitialNumberOfRobots=" + std::to_string(robots)},
      registry);
  Arena arena = Arena::load(experiment.params.environmentImage, experiment.params.width,
                            experiment.params.height);
  TempDir dir;
  RunDirectory out{dir.path};
  Simulation sim{experiment.config, experiment.params, arena, *experiment.plugin.descriptor, out};
};

// robots other than I within RADIUS of robot I, ascending, by testing every pair
std::vector<int> bruteNeighbours(const Simulation& sim, int i, float radius) {
  std::vector<int> expected;
  for (int j = 0; j < sim.robotCount(); ++j) {
    const float dx = sim.x()[j] - sim.x()[i], dy = sim.y()[j] - sim.y()[i];
    if (j != i && dx * dx + dy * dy <= radius * radius) expected.push_back(j);
  }
  return expected;
}

TEST(Simulation, SameSeedSameStateAfter10000Iterations) {
  const std::vector<std::string> set = {"gRandomSeed=42", "gInitialNumberOfRobots=40"};
  const uint64_t a = runWander(10000, set);
  const uint64_t b = runWander(10000, set);
  EXPECT_EQ(a, b);
}

TEST(Simulation, DifferentSeedDifferentState) {
  EXPECT_NE(runWander(2000, {"gRandomSeed=42", "gInitialNumberOfRobots=40"}),
            runWander(2000, {"gRandomSeed=43", "gInitialNumberOfRobots=40"}));
}

TEST(Simulation, ThreadCountDoesNotChangeTheResult) {
  const std::vector<std::string> base = {"gRandomSeed=5", "gInitialNumberOfRobots=60"};
  auto with = [&](int threads) {
    auto s = base;
    s.push_back("gThreads=" + std::to_string(threads));
    return runWander(3000, s);
  };
  const uint64_t one = with(1);
  EXPECT_EQ(one, with(2));
  EXPECT_EQ(one, with(3));
}

// timing the phases (the benchmark's --phases) changes nothing of the run, and times each
// phase of each step: on one thread sense and control apart, on two together under sense
TEST(Simulation, TimedPhasesLeaveTheRunAsItIs) {
  for (int threads : {1, 2}) {
    auto timedRun = [&](bool timed) {
      const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
      const Experiment e = loadExperiment(SWARMSIM_SOURCE_DIR "/config/wander.properties",
                                          {"gSnapshots=false", "gWanderCsv=false", "gRandomSeed=9",
                                           "gThreads=" + std::to_string(threads)},
                                          registry);
      const Arena arena = Arena::load(e.params.environmentImage, e.params.width, e.params.height);
      TempDir dir;
      RunDirectory out(dir.path);
      Simulation sim(e.config, e.params, arena, *e.plugin.descriptor, out);
      PhaseTimes times;
      if (timed) sim.setPhaseTimes(&times);
      // (every step on both threads: one on one thread would time its control apart)
      sim.setThreadUse(Simulation::ThreadUse::All);
      sim.start();
      for (int i = 0; i < 300; ++i) sim.step();
      return std::make_pair(sim.world().stateHash(), times);
    };
    const auto [plainHash, none] = timedRun(false);
    const auto [timedHash, times] = timedRun(true);
    EXPECT_EQ(plainHash, timedHash) << threads << " threads";
    EXPECT_EQ(none.steps, 0);
    EXPECT_EQ(times.steps, 300);
    for (int p = 0; p < PhaseTimes::kCount; ++p) {
      if (p == PhaseTimes::Control && threads > 1) {
        EXPECT_EQ(times.ns[p], 0.0) << PhaseTimes::kNames[p];
      } else {
        EXPECT_GT(times.ns[p], 0.0) << PhaseTimes::kNames[p] << ", " << threads << " threads";
      }
    }
  }
}

TEST(Simulation, NeighboursMatchBruteForceAtAnyRadius) {
  // 100 robots (tested robot against robot) and 300 (through the grid, whose cells are
  // rebuilt for each radius)
  for (const int robots : {100, 300}) {
    WanderSim w(robots);
    Simulation& sim = w.sim;
    sim.start();
    std::vector<int> got;
    for (int it = 0; it < 300; ++it) {
      sim.step();
      if (it % 100 != 0) continue;
      for (float radius : {128.0f, 40.0f, 300.0f}) {
        // (and every robot's lists at once: the same lists)
        const NeighbourLists lists = sim.neighbourLists(radius);
        for (int i = 0; i < sim.robotCount(); ++i) {
          sim.neighbors(i, radius, got);
          ASSERT_EQ(got, bruteNeighbours(sim, i, radius))
              << robots << " robots, robot " << i << " radius " << radius;
          ASSERT_EQ(std::vector<int>(lists.of(i).begin(), lists.of(i).end()), got);
        }
      }
    }
  }
}

// asks for every robot's neighbours in onStep and compares with brute force on the positions
// the step left behind
struct NeighbourChecker : Observer {
  int checked = 0;
  void onStep(WorldView& view) override {
    auto& sim = static_cast<Simulation&>(view);
    std::vector<int> got;
    const NeighbourLists lists = sim.neighbourLists(128);
    for (int i = 0; i < sim.robotCount(); ++i) {
      sim.neighbors(i, 128, got);
      EXPECT_EQ(got, bruteNeighbours(sim, i, 128)) << "robot " << i << " at " << sim.iteration();
      EXPECT_EQ(std::vector<int>(lists.of(i).begin(), lists.of(i).end()), got);
    }
    ++checked;
  }
};

TEST(Simulation, NeighboursAfterMoveSeeTheNewPositionsInTheSameIteration) {
  // a query before the first step (iteration 0, start positions), then queries in onStep of
  // iteration 0 (after the robots moved): the second must not reuse the first one's cells
  // (100 robots: the pairwise rows; 300: the cells)
  for (const int robots : {100, 300}) {
    WanderSim w(robots);
    Simulation& sim = w.sim;
    NeighbourChecker checker;
    sim.addObserver(&checker);
    sim.start();
    std::vector<int> before;
    for (int i = 0; i < sim.robotCount(); ++i) sim.neighbors(i, 128, before);
    sim.neighbourLists(128);
    for (int it = 0; it < 3; ++it) sim.step();
    EXPECT_EQ(checker.checked, 3);
  }
}

TEST(Simulation, EpochHooksAndRunDirectoryFiles) {
  const PluginRegistry registry({SWARMSIM_PLUGIN_DIR});
  const Experiment e =
      loadExperiment(SWARMSIM_SOURCE_DIR "/config/wander.properties",
                     {"gMaxIt=2500", "gLogEpoch=1000", "gSnapshots=false"}, registry);
  const Arena arena = Arena::load(e.params.environmentImage, e.params.width, e.params.height);
  TempDir dir;
  RunDirectory out(dir.path);
  Simulation sim(e.config, e.params, arena, *e.plugin.descriptor, out);
  sim.start();
  for (int i = 0; i < 2500; ++i) sim.step();
  sim.finish();
  // wander logs one row per epoch: after iterations 1000 and 2000
  std::ifstream csv(dir.path / "wander.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 2);
}

}  // namespace
}  // namespace swarmsim
