// learning_readings_test.cpp — the readings of the update the paper leaves open
// (LearningOptions: gLearningUpdateValue, gMultiplierClamp, gInitialMultiplierDraw,
// gLearningSign), with the numbers worked by hand.
#include <gtest/gtest.h>

#include <vector>

#include "evo_il_genome.h"
#include "learning.h"

namespace swarmsim::medea {
namespace {

using testing::EvoIlGenome;

LearningRule evoIl(LearningOptions options) {
  return LearningRule::of(LearningMode::EvoIl, 1.02, options);
}

TEST(LearningReadings, EveryMultiplierMovesByTheConsumedValue) {
  // m_0 = 0.1, m_1 = -0.2, LR 1.02, LS +1; gLearningUpdateValue = consumed
  LearningOptions options;
  options.updateByConsumedValue = true;
  const LearningRule rule = evoIl(options);
  const EvoIlGenome g(0.1, -0.2, 1.02, 0.3);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  state.multiplierSeen(0, rng);
  // +625 first: only m_0 is known; m_0 += (1.02 - 1/1) * 625 / 625 = 0.02
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), 0.12, 1e-12);
  // -400 next (type 1 met by consuming it): C_1 = 1, C_total = 2, spread 625 - (-400) = 1025;
  // both multipliers move by the consumed value -400, each with its own count term:
  //   m_1 = -0.2 + (1.02 - 1/2) * -400 / 1025 = -0.2 - 208/1025 = -0.402926...
  //   m_0 = 0.12 + (1.02 - 1/2) * -400 / 1025 = 0.12 - 208/1025 = -0.082926...
  // (by each type's own value m_0 would have risen by 325/1025 instead)
  state.consume(1, -400, rng);
  EXPECT_NEAR(state.multiplier(1), -0.2 - 208.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(0), 0.12 - 208.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(0), -0.0829268, 1e-7);
  // +625 again: C_0 = 2, C_total = 3; m_0 += (1.02 - 2/3) 625/1025, m_1 += (1.02 - 1/3) 625/1025
  const double m0 = state.multiplier(0), m1 = state.multiplier(1);
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), m0 + (1.02 - 2.0 / 3.0) * 625.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(1), m1 + (1.02 - 1.0 / 3.0) * 625.0 / 1025.0, 1e-12);
}

TEST(LearningReadings, WithoutTheClampAnUpdateGoesPastOne) {
  // m_0 = 0.9, m_1 = -0.8, LR 1.5, LS +1, gMultiplierClamp = false
  LearningOptions options;
  options.clamp = false;
  const LearningRule rule = evoIl(options);
  const EvoIlGenome g(0.9, -0.8, 1.5, 1.0);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  // -400 first: m_1 = -0.8 + (1.5 - 1) * -400 / 400 = -1.3 (the clamp would stop it at -1)
  state.consume(1, -400, rng);
  EXPECT_NEAR(state.multiplier(1), -1.3, 1e-12);
  // +625: spread 1025, C_y / C_total = 1/2 for both
  //   m_0 = 0.9 + (1.5 - 0.5) * 625 / 1025 = 1.509756...
  //   m_1 = -1.3 + (1.5 - 0.5) * -400 / 1025 = -1.690243...
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), 0.9 + 625.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(0), 1.5097561, 1e-7);
  EXPECT_NEAR(state.multiplier(1), -1.3 - 400.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(1), -1.6902439, 1e-7);
}

TEST(LearningReadings, IlDrawsEveryInitialMultiplierAtLoad) {
  const GenomeLayout layout = GenomeLayout::make(LearningMode::Il, 4, 2, {-1, 1}, {1, 1.5});
  std::vector<double> genes(layout.size, 0.0);
  genes[layout.learningSignIndex] = 0.5;
  LearningOptions options;
  options.meetAllAtLoad = true;
  const LearningRule rule = LearningRule::of(LearningMode::Il, 1.02, options);
  LearningState state(2);
  // the load's stream gives m_0 then m_1; no stream is an error
  EXPECT_THROW(state.startLife(rule, layout, genes), std::invalid_argument);
  Rng load(42), same(42);
  state.startLife(rule, layout, genes, 0, 0, &load);
  const double m0 = same.uniform(-1.0, 1.0), m1 = same.uniform(-1.0, 1.0);
  EXPECT_TRUE(state.knowsAll());
  EXPECT_DOUBLE_EQ(state.multiplier(0), m0);
  EXPECT_DOUBLE_EQ(state.multiplier(1), m1);
  // a ray's first sight draws nothing more from the controller's stream
  Rng control(7), untouched(7);
  EXPECT_DOUBLE_EQ(state.multiplierSeen(1, control), m1);
  EXPECT_EQ(control.uniform(0.0, 1.0), untouched.uniform(0.0, 1.0));
  // +625: m_0 += (1.02 - 1) * 625 / 625 = 0.02; m_1 is known with V_1 = 0, so it stays
  state.consume(0, 625, control);
  EXPECT_NEAR(state.multiplier(0), m0 + 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(state.multiplier(1), m1);
}

TEST(LearningReadings, TheSignCanBeTheGenesValue) {
  // gLearningSign = gene: LS = 0.3 (the gene), not +1. m_0 = 0.1, LR 1.02:
  //   +625 first: m_0 += 0.3 * (1.02 - 1) * 625 / 625 = 0.006 -> 0.106
  //   then -400:  m_1 = -0.2 + 0.3 * (1.02 - 1/2) * -400 / 1025 = -0.2 - 62.4 / 1025
  LearningOptions options;
  options.signIsGene = true;
  const LearningRule rule = evoIl(options);
  const EvoIlGenome g(0.1, -0.2, 1.02, 0.3);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  EXPECT_EQ(state.learningSign(), 0.3);
  Rng rng(1);
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), 0.106, 1e-12);
  state.consume(1, -400, rng);
  EXPECT_NEAR(state.multiplier(1), -0.2 - 62.4 / 1025.0, 1e-12);
}

TEST(LearningReadings, TheDefaultsAreTheRuleAsBefore) {
  const LearningOptions options;
  EXPECT_FALSE(options.updateByConsumedValue);
  EXPECT_TRUE(options.clamp);
  EXPECT_FALSE(options.meetAllAtLoad);
  EXPECT_FALSE(options.signIsGene);
}

}  // namespace
}  // namespace swarmsim::medea
