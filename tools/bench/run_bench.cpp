// run_bench.cpp — the whole-run benchmark: robot-steps per second of the engine with a plugin
// on the study's world. Not a test: it prints numbers, it asserts nothing.
//
//   swarmsim_bench [--iterations N] [--repeat K] [--phases] [--cpu-time] [--scaling] [--pair]
//                  [--threads T] [CASE...]
//   a case is NAME=FILE.properties[,KEY=VALUE...]; without cases it runs the standard set.
//   --cpu-time: per second of the process's processor time instead of wall time (on a loaded
//   machine a run is off its processor much of the time, which wall time counts)
//   --scaling: the density-scaling set instead (scalingBenchCases: 100 to 10,000 robots),
//   with how fast one core reads memory before and after them (a large swarm's step is bound
//   by its caches and memory, and this VM's memory has slow phases: the regime its figures
//   belong to)
//   --phases: one more run of each case with a clock read after each phase of the step
//   (Simulation::setPhaseTimes), printed as nanoseconds per robot-step and share of the step
//   --pair: one more round of each case as two independent runs side by side, one per thread,
//   printed with their sum against the best single run (what two cores give right now, the
//   ceiling of a gThreads = 2 figure), and once, first, how long a cache line takes from one
//   thread to the other: the price of every line one thread writes and the other reads, which
//   on this VM is 170-230 ns at some times (where two threads on one run gain little) and
//   less at others
//   --threads T: each case's runs also with gThreads = T, in turn with the one-thread runs,
//   printed with their best against the best on one thread (issue 25's measure) and with the
//   cache line's way between the processors before and after them (the regime the ratio was
//   measured in: on this VM it switches between about 50-90 ns and 160-230 ns, and with it a
//   two-thread ratio); with --phases, the phases of a T-thread run too
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bench_run.h"
#include "config/value_text.h"

using namespace swarmsim;

namespace {

// ARG as a whole number from 1 to MAX (the integers of a .properties value: value_text), or
// nothing (not an integer, or out of range)
std::optional<long long> positive(const char* arg, long long max) {
  const value_text::IntResult n = value_text::parseInt(arg);
  if (n.status != value_text::IntStatus::Ok || n.value < 1 || n.value > max) return std::nullopt;
  return n.value;
}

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

// robot-steps per second of ITERATIONS steps of RUN (per second of processor time with
// CPUTIME)
double stepRate(BenchRun& run, int64_t iterations, bool cpuTime) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processSeconds();
  for (int64_t i = 0; i < iterations; ++i) run.sim().step();
  const double s = cpuTime ? processSeconds() - c0
                           : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                                 .count();
  return static_cast<double>(iterations) * run.params().robotCount / s;
}

// robot-steps per second of ITERATIONS iterations, after the world is built (per second of
// processor time with CPUTIME)
double runOnce(const BenchCase& c, int64_t iterations, const PluginRegistry& registry,
               bool cpuTime) {
  BenchRun run(c, iterations, registry);
  return stepRate(run, iterations, cpuTime);
}

// the rates of two runs of case C stepped side by side, one per thread, started together once
// both worlds are built (wall time: the question is what the two cores do at once)
std::pair<double, double> runPair(const BenchCase& c, int64_t iterations,
                                  const PluginRegistry& registry) {
  BenchRun first(c, iterations, registry), second(c, iterations, registry);
  std::atomic<int> ready{0};
  const auto steps = [&](BenchRun& run) {
    ready.fetch_add(1);
    while (ready.load() < 2) std::this_thread::yield();
    return stepRate(run, iterations, false);
  };
  double secondRate = 0;
  std::thread other([&] { secondRate = steps(second); });
  const double firstRate = steps(first);
  other.join();
  return {firstRate, secondRate};
}

// nanoseconds a cache line written by one thread takes to reach another that waits for it: two
// threads, on the first two processors this process may use, hand a counter to each other,
// each waiting for the other's value (one way: half a round trip); -1 with one processor
double lineHandOffNs() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return -1;
  int processors[2] = {-1, -1};
  for (int c = 0, found = 0; c < CPU_SETSIZE && found < 2; ++c) {
    if (CPU_ISSET(c, &allowed)) processors[found++] = c;
  }
  if (processors[1] < 0) return -1;
  const auto pinTo = [](int processor) {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(processor, &one);
    pthread_setaffinity_np(pthread_self(), sizeof one, &one);
  };
  struct alignas(64) Line {
    std::atomic<long> value{0};
  };
  static Line line;
  line.value.store(0);
  constexpr long kRounds = 100000;
  const auto handOff = [](long first) {
    for (long v = first; v < 2 * kRounds; v += 2) {
      while (line.value.load(std::memory_order_acquire) != v) {
      }
      line.value.store(v + 1, std::memory_order_release);
    }
  };
  double ns = 0;
  std::thread first([&] {
    pinTo(processors[0]);
    const auto t0 = std::chrono::steady_clock::now();
    handOff(0);
    ns = 1e9 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
         (2.0 * kRounds);
  });
  std::thread second([&] {
    pinTo(processors[1]);
    handOff(1);
  });
  first.join();
  second.join();
  return ns;
}

// the way between the processors as one line of output ("a cache line ... N ns")
void printLineHandOff(const char* when) {
  const double ns = lineHandOffNs();
  if (ns < 0) {
    std::printf("a cache line between two processors%s: one processor only\n", when);
  } else {
    std::printf("a cache line from one processor to the other%s: %.0f ns\n", when, ns);
  }
}

// gigabytes a second one core reads from memory: a 256 MB array summed, best of three passes
// (the sum's integer additions, which the compiler may vectorise without changing it). The
// array lives only for the measure, so the cases run with the memory they had before
double memoryReadGBs() {
  const std::vector<uint64_t> words(size_t{32} << 20, 1);
  double best = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    // (eight sums, so that the loads are not one chain of additions)
    uint64_t part[8] = {};
    for (size_t i = 0; i < words.size(); i += 8) {
      for (size_t k = 0; k < 8; ++k) part[k] += words[i + k];
    }
    uint64_t sum = 0;
    for (const uint64_t p : part) sum += p;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sum != words.size()) return -1;  // (and the sum is used)
    best = std::max(best, static_cast<double>(words.size() * sizeof(uint64_t)) / s / 1e9);
  }
  return best;
}
void printMemoryRead(const char* when) {
  std::printf("one core reads memory at %.1f GB/s%s (256 MB, best of three)\n", memoryReadGBs(),
              when);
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
  int repeat = 3, threads = 1;
  bool phases = false, cpuTime = false, pair = false;
  bool scaling = false;
  std::vector<BenchCase> cases;
  // (a number option's value: a whole number from 1 to MAX, else one line and exit 2)
  const auto number = [&](int& i, long long max) -> std::optional<long long> {
    const char* option = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s: %s needs a value\n", argv[0], option);
      return std::nullopt;
    }
    const std::optional<long long> value = positive(argv[++i], max);
    if (!value) {
      std::fprintf(stderr, "%s: %s takes a whole number from 1 to %lld, not '%s'\n", argv[0],
                   option, max, argv[i]);
    }
    return value;
  };
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--iterations")) {
      const auto n = number(i, 1'000'000'000'000LL);
      if (!n) return 2;
      iterations = *n;
    } else if (!std::strcmp(argv[i], "--repeat")) {
      const auto n = number(i, 1000);
      if (!n) return 2;
      repeat = static_cast<int>(*n);
    } else if (!std::strcmp(argv[i], "--threads")) {
      const auto n = number(i, 256);
      if (!n) return 2;
      threads = static_cast<int>(*n);
    } else if (!std::strcmp(argv[i], "--phases")) {
      phases = true;
    } else if (!std::strcmp(argv[i], "--cpu-time")) {
      cpuTime = true;
    } else if (!std::strcmp(argv[i], "--scaling")) {
      scaling = true;
    } else if (!std::strcmp(argv[i], "--pair")) {
      pair = true;
    } else if (std::strchr(argv[i], '=')) {
      cases.push_back(parseCase(argv[i]));
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--iterations N] [--repeat K] [--phases] [--cpu-time] [--scaling] "
          "[--pair] [--threads T] [NAME=FILE[,KEY=VALUE...]]\n",
          argv[0]);
      return 2;
    }
  }
  if (scaling) {
    const std::vector<BenchCase> more = scalingBenchCases();
    cases.insert(cases.end(), more.begin(), more.end());
  }
  if (cases.empty()) cases = standardBenchCases();
  // (--threads compares T threads with one: a case of its own thread count would be neither)
  for (const BenchCase& c : cases) {
    for (const std::string& o : c.overrides) {
      if (threads > 1 && o.rfind("gThreads=", 0) == 0) {
        std::fprintf(stderr, "%s: case %s sets gThreads, which --threads sets for its runs\n",
                     argv[0], c.name.c_str());
        return 2;
      }
    }
  }
  const PluginRegistry registry(PluginRegistry::defaultSearchPath());
  if (pair || threads > 1) printLineHandOff("");
  if (scaling) printMemoryRead("");
  std::printf("%-24s %12s %16s %16s\n", "case", "iterations", "best robot-st/s", "median");
  for (const BenchCase& c : cases) {
    try {
      // (with --threads, the runs on T threads in turn with those on one)
      BenchCase onThreads = c;
      onThreads.overrides.push_back("gThreads=" + std::to_string(threads));
      std::vector<double> rates, threadRates;
      for (int k = 0; k < repeat; ++k) {
        rates.push_back(runOnce(c, iterations, registry, cpuTime));
        if (threads > 1) threadRates.push_back(runOnce(onThreads, iterations, registry, cpuTime));
      }
      std::sort(rates.begin(), rates.end());
      std::printf("%-24s %12lld %16.0f %16.0f\n", c.name.c_str(),
                  static_cast<long long>(iterations), rates.back(), rates[rates.size() / 2]);
      if (threads > 1) {
        std::sort(threadRates.begin(), threadRates.end());
        std::printf("  %-22s %12s %16.0f %16.0f   best %.2fx the best on one\n",
                    (std::to_string(threads) + " threads").c_str(), "", threadRates.back(),
                    threadRates[threadRates.size() / 2], threadRates.back() / rates.back());
        printLineHandOff(" after them");
      }
      if (phases) printPhases(c, iterations, registry);
      if (phases && threads > 1) {
        std::printf("  %d threads:\n", threads);
        printPhases(onThreads, iterations, registry);
      }
      if (pair) {
        const auto [a, b] = runPair(c, iterations, registry);
        std::printf("  %-22s %12s %16.0f %16.0f   sum %.2fx the best single run\n",
                    "two side by side", "", a, b, (a + b) / rates.back());
      }
      std::fflush(stdout);
    } catch (const std::exception& err) {
      std::printf("%-24s failed: %s\n", c.name.c_str(), err.what());
    }
  }
  if (scaling) printMemoryRead(" after them");
  return 0;
}
