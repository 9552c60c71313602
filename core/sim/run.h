// run.h — one run loaded, checked and built, with its folder: what the command line and the
// Python module share, so that both load, validate, build and record a run the same way.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arena/arena.h"
#include "arena/ground.h"
#include "sim/experiment.h"
#include "sim/run_directory.h"
#include "sim/run_folder.h"
#include "sim/simulation.h"
#include "sim/snapshot_observer.h"

namespace swarmsim {

class Run {
 public:
  // loads REQUEST's properties with its overrides, validates every key (engine and plugin),
  // draws the seed if unset, loads the images, checks the folder, builds the world and the
  // plugin, then claims the folder for this run alone. Throws ConfigError on bad input and
  // SetupInterrupted once STOP (if given) turns nonzero; nothing is written then.
  // request.writeFolder false: no run folder at all; the plugin's files go to a private
  // temporary folder, removed with the run
  Run(const RunRequest& request, const PluginRegistry& plugins,
      const std::atomic<int>* stop = nullptr);
  ~Run();
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  // the folder's first files (config.properties, run.json "running", log.txt, snapshots/)
  // and the log sinks; throws OutputError when a file cannot be written
  void open();
  // run.json after DONE iterations in SECONDS: complete when ERROR is empty, else failed
  // with it. OUTPUT_ERROR: the failure is a file that cannot be written (the folder's disk
  // reserve is given back first, so that run.json can still say so). Writes nothing without
  // a folder; a run.json that cannot be written throws OutputError
  void record(int64_t done, double seconds, const std::string& error, bool outputError = false);

  // the run's files are done (Python's close()): the log sinks, the folder's
  // lock and the temporary folder go; the state stays for whoever still reads it
  void closeFolder();

  Simulation& sim() { return *sim_; }
  const Experiment& experiment() const { return *experiment_; }
  RunRecord& runRecord() { return output_->record; }
  const std::filesystem::path& dir() const { return dir_; }
  bool writesFolder() const { return writeFolder_; }

 private:
  std::unique_ptr<Experiment> experiment_;
  std::unique_ptr<Arena> arena_;
  std::unique_ptr<Ground> ground_;  // the floor image, when gGroundImageFilename is set
  std::filesystem::path dir_;
  bool writeFolder_ = true;
  bool temporaryDir_ = false;
  uint64_t logging_ = 0;  // our log set-up (setupLogging), 0: none
  LogLevel logLevel_ = LogLevel::Info;
  bool quiet_ = false;
  std::unique_ptr<RunDirectory> output_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<RunFolderClaim> claim_;
  std::unique_ptr<SnapshotObserver> snapshots_;
};

}  // namespace swarmsim
