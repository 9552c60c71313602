// run_bench.cpp — the whole-run benchmark: robot-steps per second of the engine with a plugin
// on the study's world. Not a test: it prints numbers, it asserts nothing.
//
//   swarmsim_bench [--iterations N] [--repeat K] [--phases] [--cpu-time] [--scaling] [CASE...]
//   a case is NAME=FILE.properties[,KEY=VALUE...]; without cases it runs the standard set.
//   --cpu-time: per second of the process's processor time instead of wall time (on a loaded
//   machine a run is off its processor much of the time, which wall time counts)
//   --scaling: the density-scaling set instead (scalingBenchCases: 100 to 10,000 robots)
//   --phases: one more run of each case with a clock read after each phase of the step
//   (Simulation::setPhaseTimes), printed as nanoseconds per robot-step and share of the step
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_run.h"

using namespace swarmsim;

namespace {

BenchCase parseCase(const std::string& text) {
  BenchCase c;
  const auto eq = text.find('=');
  c.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  size_t comma;
  c.properties = rest.substr(0, comma = rest.find(','));
  while (comma != std::string::npos) {
    rest = rest.substr(comma + 1);
    comma = rest.find(',');
    c.overrides.push_back(rest.substr(0, comma));
  }
  return c;
}

// the seconds of processor time this process has used (all its threads)
double processSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// robot-steps per second of ITERATIONS iterations, after the world is built (per second of
// processor time with CPUTIME)
double runOnce(const BenchCase& c, int64_t iterations, const PluginRegistry& registry,
               bool cpuTime) {
  BenchRun run(c, iterations, registry);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processSeconds();
  for (int64_t i = 0; i < iterations; ++i) run.sim().step();
  const double s = cpuTime ? processSeconds() - c0
                           : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                                 .count();
  return static_cast<double>(iterations) * run.params().robotCount / s;
}

// one more run of case C, its phases timed, printed under its row
void printPhases(const BenchCase& c, int64_t iterations, const PluginRegistry& registry) {
  BenchRun run(c, iterations, registry);
  PhaseTimes times;
  run.sim().setPhaseTimes(&times);
  for (int64_t i = 0; i < iterations; ++i) run.sim().step();
  double total = 0;
  for (double ns : times.ns) total += ns;
  const double robotSteps = static_cast<double>(times.steps) * run.params().robotCount;
  for (int p = 0; p < PhaseTimes::kCount; ++p) {
    std::printf("  %-22s %12.1f ns/robot-step %6.1f%%\n", PhaseTimes::kNames[p],
                times.ns[p] / robotSteps, 100.0 * times.ns[p] / total);
  }
  std::printf("  %-22s %12.1f ns/robot-step\n", "step", total / robotSteps);
}

}  // namespace

int main(int argc, char** argv) {
  int64_t iterations = 20000;
  int repeat = 3;
  bool phases = false, cpuTime = false;
  bool scaling = false;
  std::vector<BenchCase> cases;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--iterations") && i + 1 < argc) {
      iterations = std::stoll(argv[++i]);
    } else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::stoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--phases")) {
      phases = true;
    } else if (!std::strcmp(argv[i], "--cpu-time")) {
      cpuTime = true;
    } else if (!std::strcmp(argv[i], "--scaling")) {
      scaling = true;
    } else if (std::strchr(argv[i], '=')) {
      cases.push_back(parseCase(argv[i]));
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--iterations N] [--repeat K] [--phases] [--cpu-time] [--scaling] "
          "[NAME=FILE[,KEY=VALUE...]]\n",
          argv[0]);
      return 2;
    }
  }
  if (scaling) {
    const std::vector<BenchCase> more = scalingBenchCases();
    cases.insert(cases.end(), more.begin(), more.end());
  }
  if (cases.empty()) cases = standardBenchCases();
  const PluginRegistry registry(PluginRegistry::defaultSearchPath());
  std::printf("%-24s %12s %16s %16s\n", "case", "iterations", "best robot-st/s", "median");
  for (const BenchCase& c : cases) {
    try {
      std::vector<double> rates;
      for (int k = 0; k < repeat; ++k) rates.push_back(runOnce(c, iterations, registry, cpuTime));
      std::sort(rates.begin(), rates.end());
      std::printf("%-24s %12lld %16.0f %16.0f\n", c.name.c_str(),
                  static_cast<long long>(iterations), rates.back(), rates[rates.size() / 2]);
      if (phases) printPhases(c, iterations, registry);
      std::fflush(stdout);
    } catch (const std::exception& err) {
      std::printf("%-24s failed: %s\n", c.name.c_str(), err.what());
    }
  }
  return 0;
}
