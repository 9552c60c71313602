// learning_test.cpp — first sight, the multiplier update and clamping, per variant.
#include "evo_il_genome.h"
#include "learning.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmsim::medea {
namespace {

using testing::EvoIlGenome;

TEST(Learning, BalancedEnvironmentSteps) {
  // balanced: +625 and -400. LR 1.02, LS +1 (gene 0.3). Genes m_0 = 0.1, m_1 = -0.2.
  const EvoIlGenome g(0.1, -0.2, 1.02, 0.3);
  const LearningRule rule = LearningRule::of(LearningMode::EvoIl, 1.02);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  EXPECT_FALSE(state.known(0));
  // first sight by a ray: m_0 = its gene
  EXPECT_DOUBLE_EQ(state.multiplierSeen(0, rng), 0.1);
  EXPECT_EQ(state.count(0), 0);
  EXPECT_EQ(state.lastValue(0), 0);

  // consume type 0 (+625): C_0 = 1, C_total = 1, V_0 = 625, V_min = 0, V_max = 625
  // m_0 += (1.02 - 1/1) * 625 / 625 = 0.02
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), 0.12, 1e-12);
  EXPECT_FALSE(state.known(1));

  // consume type 1 (-400), first sight by consumption: m_1 = -0.2, then C_1 = 1, C_total = 2,
  // V_1 = -400, V_min = -400, V_max = 625 so V_max - V_min = 1025, and C_y / C_total = 0.5:
  //   m_1 += (1.02 - 0.5) * -400 / 1025 = -208 / 1025 = -0.2029268...   (the "-0.203")
  //   m_0 += (1.02 - 0.5) *  625 / 1025 =  325 / 1025 = +0.3170731...   (the "+0.317")
  state.consume(1, -400, rng);
  EXPECT_EQ(state.minValue(), -400);
  EXPECT_EQ(state.maxValue(), 625);
  EXPECT_NEAR(state.multiplier(1), -0.2 - 208.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(0), 0.12 + 325.0 / 1025.0, 1e-12);
  EXPECT_NEAR(208.0 / 1025.0, 0.203, 0.0005);
  EXPECT_NEAR(325.0 / 1025.0, 0.317, 0.0005);

  // type 0 again: C_0 = 2, C_total = 3
  //   m_0 += (1.02 - 2/3) * 625 / 1025,  m_1 += (1.02 - 1/3) * -400 / 1025
  const double m0 = state.multiplier(0), m1 = state.multiplier(1);
  state.consume(0, 625, rng);
  EXPECT_NEAR(state.multiplier(0), m0 + (1.02 - 2.0 / 3.0) * 625.0 / 1025.0, 1e-12);
  EXPECT_NEAR(state.multiplier(1), m1 + (1.02 - 1.0 / 3.0) * -400.0 / 1025.0, 1e-12);
  EXPECT_EQ(state.total(), 3);
}

TEST(Learning, TheValueBoundsStartWhereTheyAreSet) {
  // V_min = -1000 and V_max = 1000 at the start of the life (gLearningValueMinStart and
  // gLearningValueMaxStart): the first +625 token moves m_0 by (1.02 - 1) * 625 / 2000
  const EvoIlGenome g(0.1, -0.2, 1.02, 0.3);
  const LearningRule rule = LearningRule::of(LearningMode::EvoIl, 1.02);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes, -1000, 1000);
  Rng rng(1);
  state.consume(0, 625, rng);
  EXPECT_EQ(state.minValue(), -1000);
  EXPECT_EQ(state.maxValue(), 1000);
  EXPECT_NEAR(state.multiplier(0), 0.1 + 0.02 * 625.0 / 2000.0, 1e-12);
  // a value beyond them widens them: -1400 gives V_min -1400, spread 2400
  state.consume(1, -1400, rng);
  EXPECT_EQ(state.minValue(), -1400);
  EXPECT_NEAR(state.multiplier(1), -0.2 + (1.02 - 0.5) * -1400.0 / 2400.0, 1e-12);
  // a new life starts them again
  state.startLife(rule, g.layout, g.genes, -1000, 1000);
  EXPECT_EQ(state.minValue(), -1000);
  EXPECT_EQ(state.total(), 0);
}

TEST(Learning, NegativeSignReversesTheSteps) {
  const EvoIlGenome g(0.0, 0.0, 1.02, -0.01);
  const LearningRule rule = LearningRule::of(LearningMode::EvoIl, 1.02);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  state.consume(1, -400, rng);  // m_1 -= (1.02 - 1) * -400 / 400 -> +0.02
  EXPECT_NEAR(state.multiplier(1), 0.02, 1e-12);
  EXPECT_EQ(state.learningSign(), -1.0);
}

TEST(Learning, MultipliersAreClampedToPlusMinusOne) {
  // LR 1.5: consuming -400 first gives m_1 += (1.5 - 1) * -400 / 400 = -0.5: -0.8 -> -1
  const EvoIlGenome g(0.9, -0.8, 1.5, 1.0);
  const LearningRule rule = LearningRule::of(LearningMode::EvoIl, 1.02);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  state.consume(1, -400, rng);
  EXPECT_EQ(state.multiplier(1), -1.0);
  // +625 next: m_0 = 0.9 + (1.5 - 0.5) * 625 / 1025 = 1.51 -> 1
  state.consume(0, 625, rng);
  EXPECT_EQ(state.multiplier(0), 1.0);
}

TEST(Learning, IlDrawsTheInitialMultiplierAndUsesTheFixedRate) {
  const GenomeLayout layout = GenomeLayout::make(LearningMode::Il, 4, 2, {-1, 1}, {1, 1.5});
  std::vector<double> genes(layout.size, 0.0);
  genes[layout.learningSignIndex] = 0.5;
  const LearningRule rule = LearningRule::of(LearningMode::Il, 1.02);
  LearningState state(2);
  state.startLife(rule, layout, genes);
  EXPECT_EQ(state.learningRate(), 1.02);
  Rng rng(42), same(42);
  const double expected = same.uniform(-1.0, 1.0);
  EXPECT_DOUBLE_EQ(state.multiplierSeen(1, rng), expected);
  EXPECT_DOUBLE_EQ(state.multiplierSeen(1, rng), expected);  // met once only
}

TEST(Learning, BaselineAndEvoNeverLearn) {
  Rng rng(1);
  const GenomeLayout base = GenomeLayout::make(LearningMode::Baseline, 4, 2, {-1, 1}, {1, 1.5});
  const std::vector<double> baseGenes(base.size, 0.0);
  const LearningRule baseRule = LearningRule::of(LearningMode::Baseline, 1.02);
  LearningState a(2);
  a.startLife(baseRule, base, baseGenes);
  a.consume(1, -400, rng);
  EXPECT_EQ(a.multiplierSeen(0, rng), 1.0);
  EXPECT_EQ(a.multiplierSeen(1, rng), 1.0);

  const GenomeLayout evo = GenomeLayout::make(LearningMode::Evo, 4, 2, {-1, 1}, {1, 1.5});
  std::vector<double> evoGenes(evo.size, 0.0);
  evoGenes[evo.multiplierIndex] = -0.4;
  evoGenes[evo.multiplierIndex + 1] = 0.7;
  const LearningRule evoRule = LearningRule::of(LearningMode::Evo, 1.02);
  LearningState b(2);
  b.startLife(evoRule, evo, evoGenes);
  b.consume(0, 625, rng);
  EXPECT_EQ(b.multiplierSeen(0, rng), -0.4);
  EXPECT_EQ(b.multiplierSeen(1, rng), 0.7);
}

TEST(Learning, ANewLifeForgetsEverything) {
  const EvoIlGenome g(0.1, -0.2, 1.02, 0.3);
  const LearningRule rule = LearningRule::of(LearningMode::EvoIl, 1.02);
  LearningState state(2);
  state.startLife(rule, g.layout, g.genes);
  Rng rng(1);
  state.consume(0, 625, rng);
  state.consume(1, -400, rng);
  state.startLife(rule, g.layout, g.genes);
  EXPECT_FALSE(state.known(0));
  EXPECT_FALSE(state.known(1));
  EXPECT_EQ(state.total(), 0);
  EXPECT_EQ(state.minValue(), 0);
  EXPECT_EQ(state.maxValue(), 0);
  EXPECT_DOUBLE_EQ(state.multiplierSeen(0, rng), 0.1);  // the gene, not the learned value
}

}  // namespace
}  // namespace swarmsim::medea
