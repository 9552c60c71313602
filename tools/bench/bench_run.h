// bench_run.h — one of the benchmarks' cases as a live simulation: the properties file and
// overrides loaded as `swarmsim` would, the world built and started, a scratch run directory
// removed again at the end. Shared by the whole-run benchmark and the micro-benchmarks that
// time a phase on a world a run has shaped (tokens eaten and respawned, robots clustered).
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <utility>
#include <string>
#include <vector>

#include "plugin/plugin_registry.h"
#include "sim/experiment.h"
#include "sim/run_directory.h"
#include "sim/simulation.h"
#include "arena/arena.h"

namespace swarmsim {

// a benchmark case: NAME=FILE.properties[,KEY=VALUE...]
struct BenchCase {
  std::string name;
  std::string properties;
  std::vector<std::string> overrides;
};

// the standard set: wander on the study's world with 2x1150 and 2x300 tokens, and mEDEA_rf
// EVO+IL in the study's three environments (when the plugin is built)
inline std::vector<BenchCase> standardBenchCases() {
  const std::string wander = SWARMSIM_SOURCE_DIR "/config/wander.properties";
  const std::string study = SWARMSIM_SOURCE_DIR "/config/gecco2017/";
  std::vector<BenchCase> cases = {
      {"wander-2x1150", wander, {"gTokenCount=1150"}},
      {"wander-2x300", wander, {"gTokenCount=300"}},
  };
  for (const char* env : {"scarce", "balanced", "abundant"}) {
    const std::string file = study + env + "-s5000-evo_il.properties";
    if (std::filesystem::exists(file)) {
      cases.push_back({std::string("medea-evo_il-") + env, file, {}});
    }
  }
  return cases;
}

// the density-scaling set: wander and mEDEA_rf EVO+IL (balanced, static) with 100, 400, 1,600
// and 10,000 robots at the study's density, 100 robots and 2x625 tokens per 1024x1024 px, the
// walled square scaled up (data/arena_square_N.png, tools/make_arenas.py); the cost per
// robot-step should not grow much with the swarm
inline std::vector<BenchCase> scalingBenchCases() {
  const std::string data = SWARMSIM_SOURCE_DIR "/data/";
  const std::string wander = SWARMSIM_SOURCE_DIR "/config/wander.properties";
  const std::string medea = SWARMSIM_SOURCE_DIR "/config/gecco2017/balanced-s0-evo_il.properties";
  struct Scale {
    int robots, side;
  };
  std::vector<BenchCase> cases;
  for (const auto& [controller, file] : {std::pair{"wander", wander}, std::pair{"medea", medea}}) {
    if (!std::filesystem::exists(file)) continue;
    for (const Scale s : {Scale{100, 1024}, Scale{400, 2048}, Scale{1600, 4096},
                          Scale{10000, 10240}}) {
      const std::string image =
          s.side == 1024 ? data + "arena_square.png"
                         : data + "arena_square_" + std::to_string(s.side) + ".png";
      const int tokens = 625 * s.robots / 100;  // per type
      cases.push_back({std::string(controller) + "-" + std::to_string(s.robots),
                       file,
                       {"gInitialNumberOfRobots=" + std::to_string(s.robots),
                        "gScreenWidth=" + std::to_string(s.side),
                        "gScreenHeight=" + std::to_string(s.side),
                        "gEnvironmentImageFilename=" + image,
                        "gTokenCount=" + std::to_string(tokens)}});
    }
  }
  return cases;
}

// a started simulation of case C (seed 1 and no snapshots unless its overrides say otherwise,
// ITERATIONS as gMaxIt)
class BenchRun {
 public:
  BenchRun(const BenchCase& c, int64_t iterations, const PluginRegistry& registry)
      : experiment_(loadExperiment(c.properties, overridesOf(c, iterations), registry)),
        arena_(Arena::load(experiment_.params.environmentImage, experiment_.params.width,
                           experiment_.params.height)),
        dir_(scratchDir()),
        out_((std::filesystem::create_directories(dir_), dir_)),
        sim_(experiment_.config, experiment_.params, arena_, *experiment_.plugin.descriptor, out_) {
    sim_.start();
  }
  ~BenchRun() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  BenchRun(const BenchRun&) = delete;
  BenchRun& operator=(const BenchRun&) = delete;

  Simulation& sim() { return sim_; }
  const WorldParams& params() const { return experiment_.params; }

 private:
  // (seed 1 and no snapshots unless the case says otherwise: a later --set wins)
  static std::vector<std::string> overridesOf(const BenchCase& c, int64_t iterations) {
    std::vector<std::string> overrides = {"gSnapshots=false", "gRandomSeed=1"};
    overrides.insert(overrides.end(), c.overrides.begin(), c.overrides.end());
    overrides.push_back("gMaxIt=" + std::to_string(iterations));
    return overrides;
  }
  // a folder of its own per run (several may be alive in one process)
  static std::filesystem::path scratchDir() {
    static std::atomic<int> runs{0};
    return std::filesystem::temp_directory_path() /
           ("swarmsim-bench-" + std::to_string(getpid()) + "-" + std::to_string(runs++));
  }

  Experiment experiment_;
  Arena arena_;
  std::filesystem::path dir_;
  RunDirectory out_;
  Simulation sim_;
};

}  // namespace swarmsim
