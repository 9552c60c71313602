// evo_il_genome.h — a small evo_il genome for the learning tests: 4 weights (unused), then m_0,
// m_1, LR and LS as the test sets them.
#pragma once

#include <vector>

#include "genome.h"

namespace swarmsim::medea::testing {

struct EvoIlGenome {
  GenomeLayout layout = GenomeLayout::make(LearningMode::EvoIl, 4, 2, {-1, 1}, {1, 1.5});
  std::vector<double> genes;
  EvoIlGenome(double m0, double m1, double rate, double sign) : genes(layout.size, 0.0) {
    genes[layout.multiplierIndex] = m0;
    genes[layout.multiplierIndex + 1] = m1;
    genes[layout.learningRateIndex] = rate;
    genes[layout.learningSignIndex] = sign;
  }
};

}  // namespace swarmsim::medea::testing
