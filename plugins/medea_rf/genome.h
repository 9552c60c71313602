// genome.h — what a genome holds for each learning variant, random genomes, mutation.
//
// Gene layout (doubles, in this order):
//   [0, W)            the network weights (elman_network.h), each in [gGeneMin, gGeneMax]
//   then, by variant:
//     baseline        nothing
//     il              LS                       the learning sign gene, in [-1, 1]
//     evo             m_0 .. m_{T-1}           one initial multiplier per token type, [-1, 1]
//     evo_il          m_0 .. m_{T-1}, LR, LS   LR in [gLearningRateMin, gLearningRateMax]
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {

enum class LearningMode { Baseline, Il, Evo, EvoIl };

// "baseline", "il", "evo", "evo_il" (the gLearningMode choices); throws std::invalid_argument
LearningMode parseLearningMode(const std::string& text);
const char* learningModeName(LearningMode mode);

struct GeneRange {
  double min = -1;
  double max = 1;
};

// where each gene of a variant lives, and its range
struct GenomeLayout {
  LearningMode mode = LearningMode::Baseline;
  int tokenTypes = 2;
  size_t weights = 0;           // the first `weights` genes are network weights
  bool hasMultipliers = false;  // m_0 .. m_{T-1} at multiplierIndex ...
  bool hasLearningRate = false;
  bool hasLearningSign = false;
  size_t multiplierIndex = 0;
  size_t learningRateIndex = 0;
  size_t learningSignIndex = 0;
  size_t size = 0;
  std::vector<GeneRange> ranges;  // one per gene

  static GenomeLayout make(LearningMode mode, size_t weightCount, int tokenTypes,
                           GeneRange weightRange, GeneRange learningRateRange);
};

// a loaded genome never changes; robots share it (sender, receivers' lists) by pointer
struct Genome {
  uint64_t id = 0;  // unique in the run: genomeId(robot, life)
  std::vector<double> genes;
};
using GenomePtr = std::shared_ptr<const Genome>;

// the id of the genome robot ROBOT loads at the start of its life number LIFE (0 = initial)
inline uint64_t genomeId(int robot, uint64_t life) {
  return (static_cast<uint64_t>(robot) << 40) | life;
}

// the initial genome: every gene uniform in its range, except the LR gene, which starts at
// initialLearningRate unless randomLearningRate (MODEL.md §8.4: it starts at 1.02)
std::vector<double> randomGenes(const GenomeLayout& layout, double initialLearningRate,
                                bool randomLearningRate, Rng& rng);

// VALUE reflected at the bounds of RANGE, as often as needed, until it lies inside
double reflectIntoRange(double value, GeneRange range);

// adds N(0, sigma^2) to every gene and reflects it back into its range
void mutate(std::vector<double>& genes, const GenomeLayout& layout, double sigma, Rng& rng);

}  // namespace swarmsim::medea
