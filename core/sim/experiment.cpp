// experiment.cpp — load, validate, run, record: the life of one run.
#include "sim/experiment.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <random>

#include "sim/build_info.h"
#include "sim/core_keys.h"
#include "sim/logging.h"
#include "sim/progress.h"
#include "sim/run_directory.h"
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

// --out, checked before anything is written: an existing one must be an empty directory (or
// --force, which never wipes the folder we stand in or any file the run reads, INPUTS); a new
// one must be creatable: its nearest existing ancestor is a writable directory
void checkOutDir(const fs::path& dir, bool force, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) {
      throw ConfigError(dir.string() + ": --out exists and is not a directory");
    }
    if (!fs::is_empty(dir, ec) && !force) {
      throw ConfigError(dir.string() +
                        ": --out directory is not empty (use --force to replace its contents)");
    }
  }
  const fs::path absolute = fs::absolute(dir).lexically_normal();
  fs::path ancestor = absolute;
  while (!ancestor.empty() && !fs::exists(ancestor, ec)) ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec)) {
    throw ConfigError(dir.string() + ": --out cannot be created: " + ancestor.string() +
                      " is not a directory");
  }
  if (::access(ancestor.c_str(), W_OK) != 0) {
    throw ConfigError(dir.string() + ": --out cannot be created: " + ancestor.string() +
                      " is not writable");
  }
  if (force && fs::exists(absolute, ec)) {
    // (compared as real paths, so that a link or a '..' cannot hide a file inside)
    const auto real = [](const fs::path& p) {
      std::error_code error;
      const fs::path canonical = fs::weakly_canonical(fs::absolute(p), error);
      return error ? fs::absolute(p).lexically_normal() : canonical;
    };
    const fs::path folder = real(absolute);
    const auto inside = [&](const fs::path& p) {
      const auto rel = real(p).lexically_relative(folder);
      return !rel.empty() && *rel.begin() != "..";
    };
    if (inside(fs::current_path())) {
      throw ConfigError(dir.string() +
                        ": --force refuses to empty a folder holding the current directory");
    }
    for (const fs::path& input : inputs) {
      if (inside(input)) {
        throw ConfigError(dir.string() + ": --force refuses to empty a folder holding " +
                          input.string() + ", which this run reads");
      }
    }
  }
}

// creates DIR (and snapshots/) fresh; with --force an old folder's contents go first
void prepareOutDir(const fs::path& dir, bool snapshots) {
  std::error_code ec;
  if (fs::exists(dir)) {
    for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
  }
  fs::create_directories(dir);
  if (snapshots) fs::create_directories(dir / "snapshots");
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
  for (const char* image : {"gEnvironmentImageFilename", "gBackgroundImageFilename"}) {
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
  // everything that can be wrong with the input is found before the folder is touched
  std::unique_ptr<Experiment> e;
  std::unique_ptr<Arena> arena;
  fs::path outDir;
  try {
    e = std::make_unique<Experiment>(loadExperiment(request.properties, request.overrides, plugins));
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
    outDir = request.outDir.empty() ? defaultRunDir(e->plugin.name, e->params.seed)
                                    : request.outDir;
    checkOutDir(outDir, request.force, e->inputs);
  } catch (const ConfigError& err) {
    std::cerr << "swarmsim: " << err.what() << "\n";
    return 2;
  }

  RunDirectory run(outDir);
  run.record.seed = e->params.seed;
  run.record.controller = e->plugin.name;
  run.record.properties = request.properties.string();
  run.record.iterations = e->params.maxIterations;
  run.record.robots = e->params.robotCount;
  run.record.startTime = isoTimeNow();
  bool folderMade = false;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<SnapshotObserver> snapshots;
  try {
    // the world and the plugin are built first: placement and plugin checks are input errors
    try {
      sim = std::make_unique<Simulation>(e->config, e->params, *arena, *e->plugin.descriptor, run);
    } catch (const ConfigError& err) {
      std::cerr << "swarmsim: " << err.what() << "\n";
      return 2;
    }
    // the run folder: config.properties, run.json (running), log.txt, snapshots/
    const bool wantSnapshots = e->config.getBool("gSnapshots");
    try {
      prepareOutDir(outDir, wantSnapshots);
    } catch (const fs::filesystem_error& err) {
      std::cerr << "swarmsim: " << outDir.string() << ": --out cannot be created: "
                << err.code().message() << "\n";
      return 2;
    }
    folderMade = true;
    writeFileAtomic(outDir / "config.properties", e->config.toProperties(e->schema));
    run.writeRunJson();
    setupLogging(request.logLevel, request.quiet, outDir / "log.txt");
    logInfo(std::string("swarmsim " SWARMSIM_VERSION " (") + gitCommit() + "), ray kernels " +
            kernelsInUse() + ", controller " + e->plugin.name + " from " +
            e->plugin.file.string());
    logInfo("seed " + std::to_string(e->params.seed) + (e->seedDrawn ? " (drawn)" : "") +
            ", " + std::to_string(e->params.robotCount) + " robots, " +
            std::to_string(e->params.maxIterations) + " iterations, output " + outDir.string());
    if (wantSnapshots) {
      snapshots = std::make_unique<SnapshotObserver>(*sim, outDir / "snapshots",
                                                     e->config.getInt("gSnapshotsFrequency"),
                                                     e->config.getBool("gSnapshotRays"));
      sim->addObserver(snapshots.get());
    }

    // the loop, with a progress line on a terminal; SIGINT/SIGTERM stop it cleanly
    interruptSignal.store(0);
    auto previousInt = std::signal(SIGINT, onInterrupt);
    auto previousTerm = std::signal(SIGTERM, onInterrupt);
    ProgressLine progress(e->params.maxIterations,
                          !request.quiet && ::isatty(STDERR_FILENO) != 0);
    const auto t0 = Clock::now();
    sim->start();
    int64_t it = 0;
    for (; it < e->params.maxIterations && interruptSignal.load() == 0; ++it) {
      sim->step();
      progress.update(it + 1);
    }
    if (interruptSignal.load() == 0) sim->finish();
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.clear();
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);

    // run.json: complete, or failed with the reason
    run.record.iterationsDone = it;
    run.record.wallSeconds = seconds;
    run.record.robotStepsPerSecond =
        seconds > 0 ? static_cast<double>(it) * e->params.robotCount / seconds : 0;
    run.record.stateHash = sim->world().stateHash();
    run.record.endTime = isoTimeNow();
    const int sig = interruptSignal.load();
    if (sig != 0) {
      run.record.status = "failed";
      run.record.error = std::string("interrupted by signal ") + std::to_string(sig) +
                         " at iteration " + std::to_string(it);
      run.writeRunJson();
      logWarning(run.record.error);
      shutdownLogging();
      return 130;
    }
    run.record.status = "complete";
    run.writeRunJson();
    logInfo("done: " + std::to_string(it) + " iterations in " + formatNumber(seconds) + " s, " +
            formatNumber(std::round(run.record.robotStepsPerSecond)) + " robot-steps/s");
    if (!request.quiet) std::cout << outDir.string() << "\n";
    shutdownLogging();
    return 0;
  } catch (const std::exception& err) {
    // an internal error: the folder keeps a run.json that says so
    std::cerr << "swarmsim: internal error: " << err.what() << "\n";
    if (folderMade) {
      run.record.status = "failed";
      run.record.error = err.what();
      run.record.endTime = isoTimeNow();
      try {
        run.writeRunJson();
      } catch (const std::exception&) {
      }
    }
    shutdownLogging();
    return 1;
  }
}

}  // namespace swarmsim
