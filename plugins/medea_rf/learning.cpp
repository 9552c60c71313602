// learning.cpp — the learning variants and one robot's learning state.
#include "learning.h"

#include <algorithm>
#include <stdexcept>

namespace swarmsim::medea {

LearningRule LearningRule::of(LearningMode mode, double fixedLearningRate,
                              LearningOptions options) {
  LearningRule rule;
  rule.mode = mode;
  rule.fixedLearningRate = fixedLearningRate;
  rule.options = options;
  switch (mode) {
    case LearningMode::Baseline:
      rule.initial = Initial::One;
      rule.learns = false;
      break;
    case LearningMode::Il:
      rule.initial = Initial::Uniform;
      rule.learns = true;
      break;
    case LearningMode::Evo:
      rule.initial = Initial::Gene;
      rule.learns = false;
      break;
    case LearningMode::EvoIl:
      rule.initial = Initial::Gene;
      rule.learns = true;
      break;
  }
  return rule;
}

LearningState::LearningState(int tokenTypes)
    : known_(static_cast<size_t>(tokenTypes), 0),
      multiplier_(static_cast<size_t>(tokenTypes), 0.0),
      count_(static_cast<size_t>(tokenTypes), 0.0),
      lastValue_(static_cast<size_t>(tokenTypes), 0.0) {}

void LearningState::startLife(const LearningRule& rule, const GenomeLayout& layout,
                              const std::vector<double>& genes, double valueMin, double valueMax,
                              Rng* loadRng) {
  if (genes.size() != layout.size) {
    throw std::invalid_argument("LearningState: genome size does not match the layout");
  }
  rule_ = &rule;
  layout_ = &layout;
  genes_ = &genes;
  // nothing met yet; every counter at 0, the value bounds where they start
  std::fill(known_.begin(), known_.end(), uint8_t{0});
  unknown_ = static_cast<int>(known_.size());
  std::fill(multiplier_.begin(), multiplier_.end(), 0.0);
  std::fill(count_.begin(), count_.end(), 0.0);
  std::fill(lastValue_.begin(), lastValue_.end(), 0.0);
  total_ = 0;
  minValue_ = valueMin;
  maxValue_ = valueMax;
  // LR and LS for this life
  learningRate_ = layout.hasLearningRate ? genes[layout.learningRateIndex] : rule.fixedLearningRate;
  if (layout.hasLearningSign && rule.options.signIsGene) {
    learningSign_ = genes[layout.learningSignIndex];
  } else {
    learningSign_ = layout.hasLearningSign && genes[layout.learningSignIndex] < 0 ? -1.0 : 1.0;
  }
  // without learning the multipliers never change: every type is known from the start
  if (!rule.learns) {
    for (size_t x = 0; x < known_.size(); ++x) {
      known_[x] = 1;
      multiplier_[x] =
          rule.initial == LearningRule::Initial::Gene ? genes[layout.multiplierIndex + x] : 1.0;
    }
    unknown_ = 0;
  } else if (rule.options.meetAllAtLoad) {
    if (loadRng == nullptr) {
      throw std::invalid_argument("LearningState: meeting every type at load needs a stream");
    }
    for (size_t x = 0; x < known_.size(); ++x) meet(static_cast<int>(x), *loadRng);
  }
}

void LearningState::meet(int type, Rng& rng) {
  const size_t x = static_cast<size_t>(type);
  unknown_ -= known_[x] ? 0 : 1;
  known_[x] = 1;
  count_[x] = 0;
  lastValue_[x] = 0;
  switch (rule_->initial) {
    case LearningRule::Initial::One:
      multiplier_[x] = 1.0;
      break;
    case LearningRule::Initial::Uniform:
      multiplier_[x] = rng.uniform(-1.0, 1.0);
      break;
    case LearningRule::Initial::Gene:
      multiplier_[x] = (*genes_)[layout_->multiplierIndex + x];
      break;
  }
}

void LearningState::learn(int type, double value) {
  if (!rule_->learns) return;
  const size_t x = static_cast<size_t>(type);
  // the counts and the values seen this life
  count_[x] += 1;
  total_ += 1;
  lastValue_[x] = value;
  minValue_ = std::min(minValue_, value);
  maxValue_ = std::max(maxValue_, value);
  const double spread = maxValue_ - minValue_;
  if (spread <= 0) return;  // only one value seen (0 at first): nothing to learn from
  // every known multiplier moves by LS (LR - C_y / C_total) V_y / (V_max - V_min), V_y its
  // type's own last value or (updateByConsumedValue) the value just consumed for all of them
  const LearningOptions& options = rule_->options;
  for (size_t y = 0; y < known_.size(); ++y) {
    if (!known_[y]) continue;
    const double v = options.updateByConsumedValue ? value : lastValue_[y];
    const double step = learningSign_ * (learningRate_ - count_[y] / total_) * v / spread;
    multiplier_[y] = options.clamp ? std::clamp(multiplier_[y] + step, -1.0, 1.0)
                                   : multiplier_[y] + step;
  }
}

}  // namespace swarmsim::medea
