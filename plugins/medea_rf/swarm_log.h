// swarm_log.h — the measurements of MODEL.md §11: epochs.csv, seasons.csv and run.json results.
//
// A token counts as positive when its credited value is > 0. Counts are attributed to the
// iteration whose consume phase collected them. Undefined ratios (nothing collected) are
// written as empty cells / null, never 0 or 0.5.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/output.h"

namespace swarmsim::medea {

// what the plugin measures on the swarm at the end of an epoch
struct SwarmSample {
  int activeRobots = 0;
  std::optional<double> meanEnergy;                   // over active robots
  std::vector<std::optional<double>> meanMultiplier;  // per type: the m_x genes (evo, evo_il)
  std::optional<double> meanLearningRate;             // the LR gene (evo_il)
  std::optional<double> meanLearningSign;             // sign of the LS gene (il, evo_il)
  std::optional<double> meanLearningSignGene;         // the LS gene itself (il, evo_il)
};

struct LogSetup {
  std::filesystem::path dir;
  int tokenTypes = 2;
  int64_t seasonLength = 0;
  int64_t maxIterations = 0;
  int64_t endWindow = 10000;
};

// positive / (positive + negative); nullopt when nothing was collected
std::optional<double> tokenRatio(int64_t positive, int64_t negative);

class SwarmLog {
 public:
  explicit SwarmLog(const LogSetup& setup);

  void tokenCollected(int64_t iteration, double value);
  void lifeEnded(bool byEnergy, double deltaEnergy);
  void genomeLoaded() {
    ++epoch_.loaded;
    ++total_.loaded;
  }

  // one epochs.csv row for the epoch that ended with iteration LAST (counts since the last
  // row), then both files rewritten; seasons.csv holds every season up to LAST
  void endEpoch(int64_t epoch, int64_t last, const SwarmSample& sample);
  // seasons.csv up to LAST and the run.json results
  void finish(int64_t last, RunOutput& output);

  const std::string& epochsText() const { return epochs_.text(); }

 private:
  struct Counts {
    int64_t positive = 0;
    int64_t negative = 0;
    int64_t endedByEnergy = 0;
    int64_t endedByAge = 0;
    int64_t loaded = 0;
    double deltaEnergySum = 0;
  };
  struct SeasonCounts {
    int64_t positive = 0;
    int64_t negative = 0;
  };
  void writeSeasons(int64_t last) const;

  LogSetup setup_;
  CsvFile epochs_;
  Counts epoch_;
  Counts total_;
  std::vector<SeasonCounts> seasons_;
  int64_t endPositive_ = 0;
  int64_t endNegative_ = 0;
};

}  // namespace swarmsim::medea
