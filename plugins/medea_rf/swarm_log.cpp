// swarm_log.cpp — per-epoch and per-season counts, written as CSV, and the run's results.
#include "swarm_log.h"

#include <algorithm>

namespace swarmsim::medea {

namespace {

std::vector<std::string> epochHeader(int tokenTypes) {
  std::vector<std::string> header = {"iteration",
                                     "epoch",
                                     "season",
                                     "positive_type",
                                     "positive_tokens",
                                     "negative_tokens",
                                     "total_token_ratio",
                                     "active_robots",
                                     "mean_energy",
                                     "mean_delta_e",
                                     "lives_ended_energy",
                                     "lives_ended_age",
                                     "genomes_loaded"};
  for (int x = 0; x < tokenTypes; ++x) {
    header.push_back("mean_initial_multiplier_" + std::to_string(x));
  }
  header.push_back("mean_learning_rate");
  header.push_back("mean_learning_sign");
  header.push_back("mean_learning_sign_gene");
  return header;
}

std::string cell(std::optional<double> value) {
  return value ? formatNumber(*value) : "";
}
std::string cell(int64_t value) {
  return std::to_string(value);
}

}  // namespace

std::optional<double> tokenRatio(int64_t positive, int64_t negative) {
  if (positive + negative == 0) return std::nullopt;
  return static_cast<double>(positive) / static_cast<double>(positive + negative);
}

SwarmLog::SwarmLog(const LogSetup& setup)
    : setup_(setup), epochs_(setup.dir / "epochs.csv", epochHeader(setup.tokenTypes)) {}

void SwarmLog::tokenCollected(int64_t iteration, double value) {
  const bool positive = value > 0;
  // this epoch, the whole run
  (positive ? epoch_.positive : epoch_.negative) += 1;
  (positive ? total_.positive : total_.negative) += 1;
  // its season
  const int64_t season = setup_.seasonLength > 0 ? iteration / setup_.seasonLength : 0;
  if (static_cast<int64_t>(seasons_.size()) <= season) {
    seasons_.resize(static_cast<size_t>(season + 1));
  }
  SeasonCounts& counts = seasons_[static_cast<size_t>(season)];
  (positive ? counts.positive : counts.negative) += 1;
  // the end window: the last gEndWindow iterations of the run
  if (iteration >= setup_.maxIterations - setup_.endWindow) {
    (positive ? endPositive_ : endNegative_) += 1;
  }
}

void SwarmLog::lifeEnded(bool byEnergy, double deltaEnergy) {
  (byEnergy ? epoch_.endedByEnergy : epoch_.endedByAge) += 1;
  (byEnergy ? total_.endedByEnergy : total_.endedByAge) += 1;
  epoch_.deltaEnergySum += deltaEnergy;
}

void SwarmLog::endEpoch(int64_t epoch, int64_t last, const SwarmSample& sample) {
  const int64_t season = setup_.seasonLength > 0 ? last / setup_.seasonLength : 0;
  const int64_t ended = epoch_.endedByEnergy + epoch_.endedByAge;
  std::vector<std::string> row = {
      cell(last + 1),
      cell(epoch),
      cell(season),
      cell(season % setup_.tokenTypes),
      cell(epoch_.positive),
      cell(epoch_.negative),
      cell(tokenRatio(epoch_.positive, epoch_.negative)),
      cell(static_cast<int64_t>(sample.activeRobots)),
      cell(sample.meanEnergy),
      ended > 0 ? formatNumber(epoch_.deltaEnergySum / static_cast<double>(ended)) : "",
      cell(epoch_.endedByEnergy),
      cell(epoch_.endedByAge),
      cell(epoch_.loaded)};
  for (int x = 0; x < setup_.tokenTypes; ++x) {
    const size_t type = static_cast<size_t>(x);
    row.push_back(type < sample.meanMultiplier.size() ? cell(sample.meanMultiplier[type]) : "");
  }
  row.push_back(cell(sample.meanLearningRate));
  row.push_back(cell(sample.meanLearningSign));
  row.push_back(cell(sample.meanLearningSignGene));
  epochs_.addRow(row);
  epochs_.flush();
  writeSeasons(last);
  epoch_ = Counts{};
}

void SwarmLog::writeSeasons(int64_t last) const {
  // one row per season from 0 to the season of LAST; the current one ends at LAST
  CsvFile file(setup_.dir / "seasons.csv",
               {"season", "start_iteration", "end_iteration", "positive_type", "positive_tokens",
                "negative_tokens", "normalised_p_minus_n"});
  const int64_t lastSeason = setup_.seasonLength > 0 ? last / setup_.seasonLength : 0;
  for (int64_t season = 0; season <= lastSeason; ++season) {
    const SeasonCounts counts = season < static_cast<int64_t>(seasons_.size())
                                    ? seasons_[static_cast<size_t>(season)]
                                    : SeasonCounts{};
    const int64_t start = season * setup_.seasonLength;
    const int64_t end =
        setup_.seasonLength > 0 ? std::min(last, start + setup_.seasonLength - 1) : last;
    const int64_t collected = counts.positive + counts.negative;
    const std::string pMinusN =
        collected > 0 ? formatNumber(static_cast<double>(counts.positive - counts.negative) /
                                     static_cast<double>(collected))
                      : "";
    file.addRow({cell(season), cell(start), cell(end), cell(season % setup_.tokenTypes),
                 cell(counts.positive), cell(counts.negative), pMinusN});
  }
  file.flush();
}

void SwarmLog::finish(int64_t last, RunOutput& output) {
  if (last >= 0) writeSeasons(last);
  output.setResult("end_total_token_ratio", tokenRatio(endPositive_, endNegative_));
  output.setResult("end_positive_tokens", static_cast<double>(endPositive_));
  output.setResult("end_negative_tokens", static_cast<double>(endNegative_));
  output.setResult("total_token_ratio", tokenRatio(total_.positive, total_.negative));
  output.setResult("total_positive_tokens", static_cast<double>(total_.positive));
  output.setResult("total_negative_tokens", static_cast<double>(total_.negative));
  output.setResult("lives_ended_energy", static_cast<double>(total_.endedByEnergy));
  output.setResult("lives_ended_age", static_cast<double>(total_.endedByAge));
  output.setResult("genomes_loaded", static_cast<double>(total_.loaded));
}

}  // namespace swarmsim::medea
