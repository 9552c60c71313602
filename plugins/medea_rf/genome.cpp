// genome.cpp — genome layouts, random genomes and Gaussian mutation with reflection.
#include "genome.h"

#include <cmath>
#include <stdexcept>

namespace swarmsim::medea {

LearningMode parseLearningMode(const std::string& text) {
  if (text == "baseline") return LearningMode::Baseline;
  if (text == "il") return LearningMode::Il;
  if (text == "evo") return LearningMode::Evo;
  if (text == "evo_il") return LearningMode::EvoIl;
  throw std::invalid_argument("learning mode '" + text + "': expected baseline, il, evo or evo_il");
}

const char* learningModeName(LearningMode mode) {
  switch (mode) {
    case LearningMode::Baseline:
      return "baseline";
    case LearningMode::Il:
      return "il";
    case LearningMode::Evo:
      return "evo";
    case LearningMode::EvoIl:
      return "evo_il";
  }
  return "?";
}

GenomeLayout GenomeLayout::make(LearningMode mode, size_t weightCount, int tokenTypes,
                                GeneRange weightRange, GeneRange learningRateRange) {
  GenomeLayout layout;
  layout.mode = mode;
  layout.tokenTypes = tokenTypes;
  layout.weights = weightCount;
  layout.ranges.assign(weightCount, weightRange);
  // the variant's genes follow the weights: multipliers, then LR, then LS
  layout.hasMultipliers = mode == LearningMode::Evo || mode == LearningMode::EvoIl;
  layout.hasLearningRate = mode == LearningMode::EvoIl;
  layout.hasLearningSign = mode == LearningMode::Il || mode == LearningMode::EvoIl;
  if (layout.hasMultipliers) {
    layout.multiplierIndex = layout.ranges.size();
    layout.ranges.insert(layout.ranges.end(), static_cast<size_t>(tokenTypes), GeneRange{-1, 1});
  }
  if (layout.hasLearningRate) {
    layout.learningRateIndex = layout.ranges.size();
    layout.ranges.push_back(learningRateRange);
  }
  if (layout.hasLearningSign) {
    layout.learningSignIndex = layout.ranges.size();
    layout.ranges.push_back(GeneRange{-1, 1});
  }
  layout.size = layout.ranges.size();
  return layout;
}

std::vector<double> randomGenes(const GenomeLayout& layout, double initialLearningRate,
                                bool randomLearningRate, Rng& rng) {
  std::vector<double> genes(layout.size);
  for (size_t g = 0; g < layout.size; ++g) {
    genes[g] = rng.uniform(layout.ranges[g].min, layout.ranges[g].max);
  }
  if (layout.hasLearningRate && !randomLearningRate) {
    genes[layout.learningRateIndex] = initialLearningRate;
  }
  return genes;
}

double reflectIntoRange(double value, GeneRange range) {
  // reflecting at both walls repeats with period 2 * width: fold into one period, then
  // mirror the upper half (the same as reflecting again and again, in constant time)
  const double width = range.max - range.min;
  if (value >= range.min && value <= range.max) return value;
  double offset = std::fmod(value - range.min, 2.0 * width);
  if (offset < 0) offset += 2.0 * width;
  if (offset > width) offset = 2.0 * width - offset;
  return range.min + offset;
}

void mutate(std::vector<double>& genes, const GenomeLayout& layout, double sigma, Rng& rng) {
  if (genes.size() != layout.size) {
    throw std::invalid_argument("mutate: genome size does not match the layout");
  }
  // (normals by the ziggurat: ~99% of them one draw, a multiply and a compare, where the polar
  // method pays a logarithm, a square root and a division for each)
  for (size_t g = 0; g < genes.size(); ++g) {
    genes[g] = reflectIntoRange(genes[g] + sigma * rng.zigguratNormal(), layout.ranges[g]);
  }
}

}  // namespace swarmsim::medea
