// plugin_test_support.h — what the plugins' unit tests share to drive a plugin without the
// engine: a run output in a scratch folder, and a world of one robot standing still.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "swarmsim/plugin.h"

namespace swarmsim::testing {

// a run output whose folder, in the system temp folder and named after NAME and the process,
// is made empty at construction and removed afterwards; results are kept in memory
class ScratchRunOutput : public RunOutput {
 public:
  explicit ScratchRunOutput(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() /
             ("swarmsim-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchRunOutput() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  ScratchRunOutput(const ScratchRunOutput&) = delete;
  ScratchRunOutput& operator=(const ScratchRunOutput&) = delete;

  const std::filesystem::path& dir() const override { return dir_; }
  void setResult(const std::string& key, std::optional<double> value) override {
    results[key] = value;
  }
  std::map<std::string, std::optional<double>> results;

 private:
  std::filesystem::path dir_;
};

// just enough world for the hooks that only look: one active robot at (POSITION, POSITION)
// facing POSITION degrees, no neighbours, no tokens, the token values of PARAMS at season 0;
// a test sets iteration_ and overrides what else its plugin asks for (a floor, say)
class StillWorld : public WorldView {
 public:
  StillWorld(const WorldParams& params, RunOutput& output, float position = 0)
      : params_(params), output_(output), position_(position) {}
  const WorldParams& params() const override { return params_; }
  int64_t iteration() const override { return iteration_; }
  int robotCount() const override { return 1; }
  const float* x() const override { return &position_; }
  const float* y() const override { return &position_; }
  const float* headingDeg() const override { return &position_; }
  double* energy() override { return &energy_; }
  const RobotStatus* status() const override { return &status_; }
  void neighbors(int, float, std::vector<int>& out) const override { out.clear(); }
  int64_t season() const override { return 0; }
  int positiveType() const override { return 0; }
  double tokenValue(int type) const override { return params_.tokenValueAt(type, 0); }
  int activeTokens(int) const override { return 0; }
  RunOutput& output() override { return output_; }

  int64_t iteration_ = 0;

 private:
  const WorldParams& params_;
  RunOutput& output_;
  float position_;
  double energy_ = 0;
  RobotStatus status_ = RobotStatus::Active;
};

}  // namespace swarmsim::testing
