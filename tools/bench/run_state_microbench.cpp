// run_state_microbench.cpp — the sense phase timed on worlds that a run has shaped: each case
// of the whole-run benchmark run for kWarmUp iterations (tokens eaten and waiting to respawn,
// robots where their controllers took them), then World::sense of every robot timed over and
// over on that state (it only writes the readings, so every iteration does the same work);
// and the control phase on that state's readings, and the plugin's onStep on its positions;
// and the whole step of a run that moves on (stepLive).
//
// The caster micro-benchmarks' random worlds spread tokens evenly, a run does not: there, 32 px
// cells were 1.43x faster than 64 px at 2x1150 tokens, while whole runs were 0.57-0.94x as fast.
// Items per second are rays per second.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_run.h"
#include "spatial/robot_neighbours.h"
#include "spatial/robot_proximity.h"

namespace swarmsim {
namespace {

constexpr int64_t kWarmUp = 2000;
// the iterations a live run is configured for (more than any benchmark steps it)
constexpr int64_t kLiveIterations = 1'000'000'000;

// the runs are built once per process, by name and kind (Google Benchmark calls each case
// several times); null for a case that is not there (mEDEA_rf not built)
BenchRun* warmRun(const std::string& name, bool live = false) {
  static const PluginRegistry registry(PluginRegistry::defaultSearchPath());
  static std::map<std::pair<std::string, bool>, std::unique_ptr<BenchRun>> runs;
  auto& run = runs[{name, live}];
  if (!run) {
    std::vector<BenchCase> cases = standardBenchCases();
    for (BenchCase& c : scalingBenchCases()) cases.push_back(std::move(c));
    for (const BenchCase& c : cases) {
      if (c.name != name) continue;
      // (a 10,000-robot step is a hundred times a 100-robot one: a tenth of the warm-up)
      const int64_t warmUp = name.ends_with("10000") ? kWarmUp / 10 : kWarmUp;
      run = std::make_unique<BenchRun>(c, live ? kLiveIterations : warmUp + 1, registry);
      for (int64_t i = 0; i < warmUp; ++i) run->sim().step();
      break;
    }
  }
  return run.get();
}

// the warm run of case NAME, or null with the benchmark skipped (its plugin not built)
BenchRun* warmRunOrSkip(benchmark::State& state, const std::string& name, bool live = false) {
  BenchRun* found = warmRun(name, live);
  if (found == nullptr) state.SkipWithError("no such case here (is its plugin built?)");
  return found;
}

// the sense of every robot, timed; LIVE: after an untimed step each time (senseLive), else on
// the same frozen state (senseInRun)
void senseOf(benchmark::State& state, const std::string& name, bool live) {
  BenchRun* found = warmRunOrSkip(state, name, live);
  if (found == nullptr) return;
  BenchRun& run = *found;
  World& world = run.sim().world();
  const int robots = run.params().robotCount;
  for (auto _ : state) {
    if (live) {
      state.PauseTiming();
      run.sim().step();
      state.ResumeTiming();
    }
    world.sense(0, robots);
    benchmark::DoNotOptimize(world.robots().hits.data());
  }
  state.SetItemsProcessed(state.iterations() * robots *
                          static_cast<int64_t>(run.params().rays.size()));
}
void senseInRun(benchmark::State& state, const std::string& name) {
  senseOf(state, name, false);
}
void senseLive(benchmark::State& state, const std::string& name) {
  senseOf(state, name, true);
}

// the whole step, timed, the run moving on: every phase with the caches as the phases before
// it left them (a whole run's speed; the paired medians of tools/compare --micro resolve a
// few percent where best-of whole runs do not). Each process's run advances by as many steps
// as the benchmark asks, so two builds time nearly, not exactly, the same stretch of the same
// trajectory. Items per second are robot-steps per second
void stepLive(benchmark::State& state, const std::string& name) {
  BenchRun* found = warmRunOrSkip(state, name, true);
  if (found == nullptr) return;
  Simulation& sim = found->sim();
  for (auto _ : state) {
    sim.step();
    benchmark::DoNotOptimize(sim.energy());
  }
  state.SetItemsProcessed(state.iterations() * found->params().robotCount);
}

// the control phase of every robot on a run's readings, timed (the controllers' states move
// on, the readings stay). Items per second are robot-steps per second
void controlInRun(benchmark::State& state, const std::string& name) {
  BenchRun* found = warmRunOrSkip(state, name);
  if (found == nullptr) return;
  Simulation& sim = found->sim();
  const int robots = found->params().robotCount;
  for (auto _ : state) {
    sim.control(0, robots);
    benchmark::DoNotOptimize(sim.world().robots().rotation.data());
  }
  state.SetItemsProcessed(state.iterations() * robots);
}

// the plugin's world-level step (Plugin::onStep: mEDEA_rf's lives, broadcasts and loads) on a
// run's frozen positions, timed (its own state moves on: energies, inboxes, lives). Items per
// second are robot-steps per second
void observeInRun(benchmark::State& state, const std::string& name) {
  BenchRun* found = warmRunOrSkip(state, name);
  if (found == nullptr) return;
  Simulation& sim = found->sim();
  for (auto _ : state) {
    sim.plugin().onStep(sim);
    benchmark::DoNotOptimize(sim.energy());
  }
  state.SetItemsProcessed(state.iterations() * found->params().robotCount);
}

// every robot's list of robots within mEDEA_rf's broadcast range (RobotNeighbours::lists,
// 128 px: what WorldView::neighbourLists returns; a new stamp each time, so made each time) on
// a run's positions, timed. Items per second are robot-steps per second
void neighbourListsInRun(benchmark::State& state, const std::string& name) {
  BenchRun* found = warmRunOrSkip(state, name);
  if (found == nullptr) return;
  const RobotArrays& robots = found->sim().world().robots();
  const WorldParams& params = found->params();
  const int n = params.robotCount;
  RobotNeighbours neighbours(static_cast<float>(params.width), static_cast<float>(params.height),
                             params.robotRadius);
  NeighbourListStore store;
  int64_t stamp = 0;
  for (auto _ : state) {
    neighbours.lists(robots.x.data(), robots.y.data(), n, ++stamp, 128.0f, store);
    benchmark::DoNotOptimize(store.ids.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}

// every robot's neighbours within mEDEA_rf's broadcast range (robotsWithinAll, 128 px: the
// table Simulation::neighbors reads) on a run's positions, timed. Items per second are
// robot-steps per second
void neighboursInRun(benchmark::State& state, const std::string& name) {
  BenchRun* found = warmRunOrSkip(state, name);
  if (found == nullptr) return;
  const RobotArrays& robots = found->sim().world().robots();
  const int n = found->params().robotCount, words = (n + 63) / 64;
  std::vector<uint64_t> rows(static_cast<size_t>(n) * static_cast<size_t>(words));
  for (auto _ : state) {
    robotsWithinAll(robots.x.data(), robots.y.data(), n, 128.0f * 128.0f, words, rows.data());
    benchmark::DoNotOptimize(rows.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}

BENCHMARK_CAPTURE(neighboursInRun, medea_abundant, std::string("medea-evo_il-abundant"));
BENCHMARK_CAPTURE(neighbourListsInRun, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(neighbourListsInRun, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(observeInRun, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(observeInRun, medea_abundant, std::string("medea-evo_il-abundant"));
BENCHMARK_CAPTURE(observeInRun, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(controlInRun, wander_2x1150, std::string("wander-2x1150"));
BENCHMARK_CAPTURE(controlInRun, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(controlInRun, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(senseInRun, wander_2x1150, std::string("wander-2x1150"));
BENCHMARK_CAPTURE(senseInRun, wander_2x300, std::string("wander-2x300"));
BENCHMARK_CAPTURE(senseInRun, medea_scarce, std::string("medea-evo_il-scarce"));
BENCHMARK_CAPTURE(senseInRun, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(senseInRun, medea_abundant, std::string("medea-evo_il-abundant"));
BENCHMARK_CAPTURE(senseInRun, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(senseInRun, wander_10000, std::string("wander-10000"));
BENCHMARK_CAPTURE(senseLive, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(senseLive, wander_10000, std::string("wander-10000"));
BENCHMARK_CAPTURE(stepLive, wander_2x1150, std::string("wander-2x1150"));
BENCHMARK_CAPTURE(stepLive, medea_scarce, std::string("medea-evo_il-scarce"));
BENCHMARK_CAPTURE(stepLive, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(stepLive, medea_abundant, std::string("medea-evo_il-abundant"));
BENCHMARK_CAPTURE(stepLive, medea_10000, std::string("medea-10000"));
BENCHMARK_CAPTURE(senseLive, wander_2x1150, std::string("wander-2x1150"));
BENCHMARK_CAPTURE(senseLive, wander_2x300, std::string("wander-2x300"));
BENCHMARK_CAPTURE(senseLive, medea_scarce, std::string("medea-evo_il-scarce"));
BENCHMARK_CAPTURE(senseLive, medea_balanced, std::string("medea-evo_il-balanced"));
BENCHMARK_CAPTURE(senseLive, medea_abundant, std::string("medea-evo_il-abundant"));

}  // namespace
}  // namespace swarmsim
