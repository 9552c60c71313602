// experiment.cpp — load, validate, run, record: the life of one run.
#include "sim/experiment.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>

#include "sim/build_info.h"
#include "sim/core_keys.h"
#include "sim/logging.h"
#include "sim/progress.h"
#include "sim/run.h"

namespace swarmsim {

namespace fs = std::filesystem;

namespace {

std::atomic<int> interruptSignal{0};

extern "C" void onInterrupt(int sig) { interruptSignal.store(sig); }

// SIGINT and SIGTERM set the flag from before the first long step (parsing, images,
// placement) to the end of the run; the previous handlers come back after
class InterruptHandlers {
 public:
  InterruptHandlers() {
    interruptSignal.store(0);
    previousInt_ = std::signal(SIGINT, onInterrupt);
    previousTerm_ = std::signal(SIGTERM, onInterrupt);
  }
  ~InterruptHandlers() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
  static int signal() { return interruptSignal.load(); }
  // throws SetupInterrupted once a signal came
  static void check(const char* during) {
    if (signal() != 0) throw SetupInterrupted(during);
  }

 private:
  void (*previousInt_)(int) = SIG_DFL;
  void (*previousTerm_)(int) = SIG_DFL;
};

}  // namespace

Experiment loadExperiment(const fs::path& file, const std::vector<std::string>& overrides,
                          const PluginRegistry& plugins) {
  RawProperties raw = parsePropertiesFile(file);
  applyOverrides(raw, overrides);
  // the plugin named by gController brings its own keys into the schema
  Experiment e;
  e.schema.add(coreKeys());
  const RawEntry* controller = raw.find("gController");
  if (!controller) {
    throw ConfigError(file.string() +
                      ": missing required key 'gController' (the controller plugin; found: " +
                      plugins.namesFound() + ")");
  }
  e.plugin = plugins.load(controller->value, controller->where.str() + ": key 'gController'");
  e.schema.add(e.plugin.descriptor->keys());
  e.config = validate(e.schema, raw);
  e.params = worldParamsFrom(e.config);
  for (const std::string& read : raw.files) e.inputs.emplace_back(read);
  for (const char* image :
       {"gEnvironmentImageFilename", "gBackgroundImageFilename", "gGroundImageFilename"}) {
    if (!e.config.getPath(image).empty()) e.inputs.push_back(e.config.getPath(image));
  }
  e.inputs.push_back(e.plugin.file);
  return e;
}

void drawSeedIfUnset(Experiment& e) {
  // a seed of -1 means "draw one"; the drawn seed is recorded like any other value
  if (e.config.getInt("gRandomSeed") >= 0) return;
  std::random_device device;
  const uint64_t drawn = ((static_cast<uint64_t>(device()) << 32) | device()) >> 12;
  auto& item = e.config.items.find("gRandomSeed")->second;
  item.value = static_cast<int64_t>(drawn);
  item.where = SourceLocation{"drawn at start", 0};
  e.params.seed = drawn;
  e.seedDrawn = true;
}

int runExperiment(const RunRequest& request, const PluginRegistry& plugins) {
  using Clock = std::chrono::steady_clock;
  const InterruptHandlers handlers;
  // load, check and build (core/sim/run.cpp): bad input is one line and exit 2, nothing written
  std::unique_ptr<Run> run;
  try {
    run = std::make_unique<Run>(request, plugins, &interruptSignal);
  } catch (const ConfigError& err) {
    std::cerr << "swarmsim: " << escapeText(err.what()) << "\n";
    return 2;
  } catch (const SetupInterrupted& during) {
    std::cerr << "swarmsim: interrupted by signal " << InterruptHandlers::signal() << " "
              << during.what() << "; nothing written\n";
    return 130;
  }
  const Experiment& e = run->experiment();
  Simulation& sim = run->sim();
  int64_t it = 0;
  try {
    run->open();
    // the loop, with a progress line on a terminal; SIGINT/SIGTERM stop it cleanly
    ProgressLine progress(e.params.maxIterations,
                          !request.quiet && ::isatty(STDERR_FILENO) != 0);
    const auto t0 = Clock::now();
    sim.start();
    for (; it < e.params.maxIterations && interruptSignal.load() == 0 && !sim.stopRequested();
         ++it) {
      sim.step();
      progress.update(it + 1);
    }
    if (interruptSignal.load() == 0) sim.finish();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.clear();

    // run.json: complete, or failed with the reason
    const int sig = interruptSignal.load();
    if (sig != 0) {
      const std::string why = std::string("interrupted by signal ") + std::to_string(sig) +
                              " at iteration " + std::to_string(it);
      run->record(it, seconds, why);
      logWarning(why);
      return 130;
    }
    // (the last lines of the log first: the log is whole once run.json says "complete")
    const double rate = seconds > 0 ? static_cast<double>(it) * e.params.robotCount / seconds : 0;
    const std::string stoppedBy = sim.stopReason();
    if (!stoppedBy.empty()) {
      logInfo("stopped by the plugin after " + std::to_string(it) + " iterations: " + stoppedBy);
    }
    logInfo("done: " + std::to_string(it) + " iterations in " + formatNumber(seconds) + " s, " +
            formatNumber(std::round(rate)) + " robot-steps/s");
    run->record(it, seconds, "");
    const fs::path dir = run->dir();
    run.reset();
    // the folder's name on stdout, for scripts; a closed pipe or a full device is an error
    if (!request.quiet) {
      std::cout << dir.string() << "\n";
      const std::string problem = flushStdout();
      if (!problem.empty()) {
        std::cerr << "swarmsim: " << problem << " (the run itself is complete in "
                  << escapeText(dir.string()) << ")\n";
        return 1;
      }
    }
    return 0;
  } catch (const std::exception& err) {
    // a run file that cannot be written, an edit the world refused to the plugin, or an
    // internal error: the run stops here and its run.json says so if it still can be written
    const bool output = dynamic_cast<const OutputError*>(&err) != nullptr;
    const bool edit = dynamic_cast<const WorldEditError*>(&err) != nullptr;
    const std::string what = edit ? "plugin '" + e.plugin.name + "' at iteration " +
                                        std::to_string(sim.iteration()) + ": " + err.what()
                                  : std::string(err.what());
    std::cerr << "swarmsim: " << (output || edit ? "" : "internal error: ") << escapeText(what)
              << "\n";
    try {
      run->record(edit ? sim.iteration() : it, 0, what, output);
    } catch (const std::exception&) {
    }
    return 1;
  }
}

std::string flushStdout() {
  std::cout.flush();
  if (std::cout) return "";
  const int error = errno;
  return std::string("cannot write to standard output: ") +
         (error != 0 ? std::strerror(error) : "write failed");
}

}  // namespace swarmsim
