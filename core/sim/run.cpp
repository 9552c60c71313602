// run.cpp — load, check, build and record one run (the command line's and the Python module's).
#include "sim/run.h"

#include <cerrno>
#include <cstdlib>
#include <system_error>

#include "sim/build_info.h"
#include "sim/logging.h"

namespace swarmsim {

namespace fs = std::filesystem;

namespace {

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

void checkNotStopped(const std::atomic<int>* stop, const char* during) {
  if (stop != nullptr && stop->load() != 0) throw SetupInterrupted(during);
}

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

// a private folder for the files of a run without a run folder
fs::path makeTemporaryDir() {
  std::string pattern = (fs::temp_directory_path() / "swarmsim-run-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw OutputError("cannot make a temporary folder " + escapeText(pattern) + ": " +
                      std::generic_category().message(errno));
  }
  return pattern;
}

}  // namespace

Run::Run(const RunRequest& request, const PluginRegistry& plugins, const std::atomic<int>* stop)
    : writeFolder_(request.writeFolder), logLevel_(request.logLevel), quiet_(request.quiet) {
  // everything that can be wrong with the input is found before the folder is touched
  experiment_ =
      std::make_unique<Experiment>(loadExperiment(request.properties, request.overrides, plugins));
  Experiment& e = *experiment_;
  checkNotStopped(stop, "while reading the configuration");
  drawSeedIfUnset(e);
  const int w = e.params.width, h = e.params.height;
  arena_ = withImage(e, "gEnvironmentImageFilename", [&](const fs::path& file) {
    return std::make_unique<Arena>(Arena::load(file, w, h));
  });
  // the background is only drawn: its size is checked, no arena is built from it
  if (!e.params.backgroundImage.empty()) {
    withImage(e, "gBackgroundImageFilename",
              [&](const fs::path& file) { Arena::checkImage(file, w, h); });
  }
  // the floor: the arena's size, every pixel a colour of the palette (when one is given)
  if (!e.params.groundImage.empty()) {
    ground_ = withImage(e, "gGroundImageFilename", [&](const fs::path& file) {
      return std::make_unique<Ground>(Ground::load(file, w, h, e.params.groundPalette));
    });
  }
  checkNotStopped(stop, "while reading the images");
  if (writeFolder_) {
    dir_ = request.outDir.empty() ? defaultRunDir(e.plugin.name, e.params.seed) : request.outDir;
    checkOutDir(dir_, request.force, e.inputs);
  } else {
    dir_ = makeTemporaryDir();
    temporaryDir_ = true;
  }

  // the world and the plugin are built next: placement and plugin checks are input errors
  output_ = std::make_unique<RunDirectory>(dir_);
  try {
    sim_ = std::make_unique<Simulation>(e.config, e.params, *arena_, *e.plugin.descriptor,
                                        *output_, stop);
  } catch (const PlacementError& err) {
    throw placementError(e.config, err);
  }
  sim_->setGround(ground_.get());
  checkNotStopped(stop, "while building the world");
  // the folder, claimed for this run alone (a second run on it is refused here)
  if (writeFolder_) claim_ = claimRunFolder(request, dir_);
  RunRecord& r = output_->record;
  r.seed = e.params.seed;
  r.controller = e.plugin.name;
  r.properties = request.properties.string();
  r.iterations = e.params.maxIterations;
  r.robots = e.params.robotCount;
  r.startTime = isoTimeNow();
}

Run::~Run() {
  // the folder's lock goes first (its file went before the last run.json, record()), as the
  // command line always did. The world and the plugin, which write nothing when they go, are
  // freed after it
  snapshots_.reset();
  closeFolder();
  sim_.reset();
}

void Run::closeFolder() {
  if (logging_ != 0) shutdownLogging(logging_);
  logging_ = 0;
  claim_.reset();
  if (temporaryDir_) {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
    temporaryDir_ = false;
  }
}

void Run::open() {
  const Experiment& e = *experiment_;
  // the log: stderr, and log.txt in a run folder
  logging_ = setupLogging(logLevel_, quiet_, writeFolder_ ? dir_ / "log.txt" : fs::path());
  if (!writeFolder_) return;
  // the run folder: config.properties, run.json (running), log.txt, snapshots/
  const bool wantSnapshots = e.config.getBool("gSnapshots");
  if (wantSnapshots) fs::create_directories(dir_ / "snapshots");
  writeFileAtomic(dir_ / "config.properties", e.config.toProperties(e.schema));
  output_->writeRunJson();
  logInfo(std::string("swarmsim " SWARMSIM_VERSION " (") + gitCommit() + "), ray kernels " +
          kernelsInUse() + ", controller " + e.plugin.name + " from " +
          escapeText(e.plugin.file.string()));
  logInfo("seed " + std::to_string(e.params.seed) + (e.seedDrawn ? " (drawn)" : "") + ", " +
          std::to_string(e.params.robotCount) + " robots, " +
          std::to_string(e.params.maxIterations) + " iterations, output " +
          escapeText(dir_.string()));
  if (wantSnapshots) {
    snapshots_ = std::make_unique<SnapshotObserver>(*sim_, dir_ / "snapshots",
                                                    e.config.getInt("gSnapshotsFrequency"),
                                                    e.config.getBool("gSnapshotRays"));
    sim_->addObserver(snapshots_.get());
  }
}

void Run::record(int64_t done, double seconds, const std::string& error, bool outputError) {
  RunRecord& r = output_->record;
  r.iterationsDone = done;
  r.wallSeconds = seconds;
  r.robotStepsPerSecond =
      seconds > 0 ? static_cast<double>(done) * experiment_->params.robotCount / seconds : 0;
  r.threads = experiment_->params.threads;
  r.stepsOnAllThreads = sim_->stepsOnAllThreads();
  r.stateHash = sim_->world().stateHash();
  r.endTime = isoTimeNow();
  r.status = error.empty() ? "complete" : "failed";
  r.error = error;
  // a plugin that ended the run early (WorldView::stopRun) says why
  r.stoppedBy = error.empty() ? sim_->stopReason() : "";
  if (!writeFolder_) return;
  if (outputError && claim_) claim_->releaseReserve();
  // (the lock file's name first: a run killed after its last run.json leaves no stale lock
  // file in a folder a campaign counts complete)
  if (claim_) claim_->unlinkLockFile();
  output_->writeRunJson();
}

}  // namespace swarmsim
