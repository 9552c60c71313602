// run_directory.h — the run's output folder, its run.json record, and plugin results.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "swarmsim/output.h"

namespace swarmsim {

// what run.json says about a run
struct RunRecord {
  std::string status = "running";  // running | complete | failed
  std::string error;               // "" = none
  std::string stoppedBy;           // "" = ran every iteration (or failed); else the plugin's reason
  uint64_t seed = 0;
  std::string controller;
  std::string properties;          // the file given with -l
  std::string startTime, endTime;  // ISO 8601, UTC
  int64_t iterations = 0;          // planned
  int64_t iterationsDone = 0;
  int robots = 0;
  double wallSeconds = 0;
  double robotStepsPerSecond = 0;
  int threads = 1;                // gThreads
  int64_t stepsOnAllThreads = 0;  // of iterationsDone (the rest on one: thread_use.h)
  uint64_t stateHash = 0;
  std::map<std::string, std::optional<double>> results;
};

class RunDirectory final : public RunOutput {
 public:
  explicit RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const override { return dir_; }
  void setResult(const std::string& key, std::optional<double> value) override {
    record.results[key] = value;
  }
  // rewrites run.json atomically from the record
  void writeRunJson() const;

  RunRecord record;

 private:
  std::filesystem::path dir_;
};

std::string runRecordJson(const RunRecord& r);
std::string isoTimeNow();
// a fresh folder name under runs/: runs/<yyyymmdd-hhmmss>-<controller>-seed<N>[-k]
std::filesystem::path defaultRunDir(const std::string& controller, uint64_t seed);

}  // namespace swarmsim
