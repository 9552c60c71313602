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
#include "sim/run_directory.h"
#include "sim/run_folder.h"
#include "sim/simulation.h"
#include "sim/snapshot_observer.h"
#include "arena/arena.h"

namespace swarmsim {

namespace fs = std::filesystem;

namespace {

std::atomic<int> interruptSignal{0};

extern "C" void onInterrupt(int sig) { interruptSignal.store(sig); }

// F(file) on the image named by a Path key; errors say which key and where it was set
template <class F>
auto withImage(const Experiment& e, const std::string& key, F&& f) {
  const SourceLocation& where = e.config.where(key);
  const fs::path file = e.config.getPath(key);
  if (file.empty()) {
    throw ConfigError(where.str() + ": key '" + key + "': value is empty; expected a PNG file");
  }
  try {
    return f(file);
  } catch (const ConfigError& err) {
    throw ConfigError(where.str() + ": key '" + key + "': " + err.what());
  }
}

// where KEY was set, for messages about two or more keys: "gX set at f.properties:3"
std::string setAt(const Config& config, const std::string& key) {
  return key + " set at " + config.where(key).str();
}

// a placement error named at the key to change, with where the others were set
ConfigError placementError(const Config& config, const PlacementError& err) {
  const std::vector<std::string>& keys = err.keys();
  std::string others;
  for (size_t i = 1; i < keys.size(); ++i) others += (i > 1 ? ", " : "") + setAt(config, keys[i]);
  return ConfigError(config.where(keys.front()).str() + ": key '" + keys.front() + "': " +
                     err.what() + " (" + others + ")");
}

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

// the run folder claimed: --out, or the new folder under runs/ named before the world was
// built (the plugin knows it), which must not exist yet
std::unique_ptr<RunFolderClaim> claimRunFolder(const RunRequest& request, const fs::path& outDir) {
  if (!request.outDir.empty()) return std::make_unique<RunFolderClaim>(outDir, request.force, false);
  try {
    return std::make_unique<RunFolderClaim>(outDir, false, true);
  } catch (const RunFolderClaim::FolderExists&) {
    throw ConfigError(escapeText(outDir.string()) +
                      ": another run made this folder at the same moment; run again, or give "
                      "--out");
  }
}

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
  const auto interrupted = [](const SetupInterrupted& during) {
    std::cerr << "swarmsim: interrupted by signal " << InterruptHandlers::signal() << " "
              << during.what() << "; nothing written\n";
    return 130;
  };
  // everything that can be wrong with the input is found before the folder is touched
  std::unique_ptr<Experiment> e;
  std::unique_ptr<Arena> arena;
  std::unique_ptr<Ground> ground;
  fs::path outDir;
  try {
    e = std::make_unique<Experiment>(loadExperiment(request.properties, request.overrides, plugins));
    InterruptHandlers::check("while reading the configuration");
    drawSeedIfUnset(*e);
    const int w = e->params.width, h = e->params.height;
    arena = withImage(*e, "gEnvironmentImageFilename", [&](const fs::path& file) {
      return std::make_unique<Arena>(Arena::load(file, w, h));
    });
    // the background is only drawn: its size is checked, no arena is built from it
    if (!e->params.backgroundImage.empty()) {
      withImage(*e, "gBackgroundImageFilename",
                [&](const fs::path& file) { Arena::checkImage(file, w, h); });
    }
    // the floor: the arena's size, every pixel a colour of the palette (when one is given)
    if (!e->params.groundImage.empty()) {
      ground = withImage(*e, "gGroundImageFilename", [&](const fs::path& file) {
        return std::make_unique<Ground>(Ground::load(file, w, h, e->params.groundPalette));
      });
    }
    InterruptHandlers::check("while reading the images");
    outDir = request.outDir.empty() ? defaultRunDir(e->plugin.name, e->params.seed)
                                    : request.outDir;
    checkOutDir(outDir, request.force, e->inputs);
  } catch (const ConfigError& err) {
    std::cerr << "swarmsim: " << escapeText(err.what()) << "\n";
    return 2;
  } catch (const SetupInterrupted& during) {
    return interrupted(during);
  }

  // the world and the plugin are built next: placement and plugin checks are input errors
  std::unique_ptr<Simulation> sim;
  RunDirectory run(outDir);
  std::unique_ptr<RunFolderClaim> claim;
  try {
    try {
      sim = std::make_unique<Simulation>(e->config, e->params, *arena, *e->plugin.descriptor, run,
                                         &interruptSignal);
    } catch (const PlacementError& err) {
      throw placementError(e->config, err);
    }
    sim->setGround(ground.get());
    InterruptHandlers::check("while building the world");
    // the folder, claimed for this run alone (a second run on it is refused here)
    claim = claimRunFolder(request, outDir);
  } catch (const ConfigError& err) {
    std::cerr << "swarmsim: " << escapeText(err.what()) << "\n";
    return 2;
  } catch (const SetupInterrupted& during) {
    return interrupted(during);
  }
  RunRecord& record = run.record;
  record.seed = e->params.seed;
  record.controller = e->plugin.name;
  record.properties = request.properties.string();
  record.iterations = e->params.maxIterations;
  record.robots = e->params.robotCount;
  record.startTime = isoTimeNow();
  std::unique_ptr<SnapshotObserver> snapshots;
  try {
    // the run folder: config.properties, run.json (running), log.txt, snapshots/
    const bool wantSnapshots = e->config.getBool("gSnapshots");
    if (wantSnapshots) fs::create_directories(outDir / "snapshots");
    writeFileAtomic(outDir / "config.properties", e->config.toProperties(e->schema));
    run.writeRunJson();
    setupLogging(request.logLevel, request.quiet, outDir / "log.txt");
    logInfo(std::string("swarmsim " SWARMSIM_VERSION " (") + gitCommit() + "), ray kernels " +
            kernelsInUse() + ", controller " + e->plugin.name + " from " +
            escapeText(e->plugin.file.string()));
    logInfo("seed " + std::to_string(e->params.seed) + (e->seedDrawn ? " (drawn)" : "") +
            ", " + std::to_string(e->params.robotCount) + " robots, " +
            std::to_string(e->params.maxIterations) + " iterations, output " +
            escapeText(outDir.string()));
    if (wantSnapshots) {
      snapshots = std::make_unique<SnapshotObserver>(*sim, outDir / "snapshots",
                                                     e->config.getInt("gSnapshotsFrequency"),
                                                     e->config.getBool("gSnapshotRays"));
      sim->addObserver(snapshots.get());
    }

    // the loop, with a progress line on a terminal; SIGINT/SIGTERM stop it cleanly
    ProgressLine progress(e->params.maxIterations,
                          !request.quiet && ::isatty(STDERR_FILENO) != 0);
    const auto t0 = Clock::now();
    sim->start();
    int64_t it = 0;
    for (; it < e->params.maxIterations && interruptSignal.load() == 0 && !sim->stopRequested();
         ++it) {
      sim->step();
      progress.update(it + 1);
    }
    if (interruptSignal.load() == 0) sim->finish();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.clear();

    // run.json: complete, or failed with the reason
    record.iterationsDone = it;
    record.wallSeconds = seconds;
    record.robotStepsPerSecond =
        seconds > 0 ? static_cast<double>(it) * e->params.robotCount / seconds : 0;
    record.stateHash = sim->world().stateHash();
    record.endTime = isoTimeNow();
    const int sig = interruptSignal.load();
    if (sig != 0) {
      record.status = "failed";
      record.error = std::string("interrupted by signal ") + std::to_string(sig) +
                     " at iteration " + std::to_string(it);
      run.writeRunJson();
      logWarning(record.error);
      shutdownLogging();
      return 130;
    }
    record.status = "complete";
    record.stoppedBy = sim->stopReason();
    run.writeRunJson();
    if (!record.stoppedBy.empty()) {
      logInfo("stopped by the plugin after " + std::to_string(it) + " iterations: " +
              record.stoppedBy);
    }
    logInfo("done: " + std::to_string(it) + " iterations in " + formatNumber(seconds) + " s, " +
            formatNumber(std::round(record.robotStepsPerSecond)) + " robot-steps/s");
    shutdownLogging();
    // the folder's name on stdout, for scripts; a closed pipe or a full device is an error
    if (!request.quiet) {
      std::cout << outDir.string() << "\n";
      const std::string problem = flushStdout();
      if (!problem.empty()) {
        std::cerr << "swarmsim: " << problem << " (the run itself is complete in "
                  << escapeText(outDir.string()) << ")\n";
        return 1;
      }
    }
    return 0;
  } catch (const std::exception& err) {
    // a run file that cannot be written, an edit the world refused to the plugin, or an
    // internal error: the run stops here and its run.json says so if it still can be written
    const bool output = dynamic_cast<const OutputError*>(&err) != nullptr;
    const bool edit = dynamic_cast<const WorldEditError*>(&err) != nullptr;
    const std::string what =
        edit ? "plugin '" + e->plugin.name + "' at iteration " +
                   std::to_string(sim->iteration()) + ": " + err.what()
             : std::string(err.what());
    std::cerr << "swarmsim: " << (output || edit ? "" : "internal error: ") << escapeText(what)
              << "\n";
    record.status = "failed";
    record.error = what;
    if (edit) record.iterationsDone = sim->iteration();
    record.endTime = isoTimeNow();
    if (output) claim->releaseReserve();
    try {
      run.writeRunJson();
    } catch (const std::exception&) {
    }
    shutdownLogging();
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
