// genome_test.cpp — gene layouts per variant, random genomes, mutation with reflection.
#include "genome.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsim::medea {
namespace {

constexpr size_t kWeights = 562;
const GeneRange kWeightRange{-1, 1};
const GeneRange kRateRange{1, 1.5};

TEST(GenomeLayout, BaselineHoldsOnlyWeights) {
  const auto layout =
      GenomeLayout::make(LearningMode::Baseline, kWeights, 2, kWeightRange, kRateRange);
  EXPECT_EQ(layout.size, 562u);
  EXPECT_FALSE(layout.hasMultipliers);
  EXPECT_FALSE(layout.hasLearningRate);
  EXPECT_FALSE(layout.hasLearningSign);
}

TEST(GenomeLayout, IlAddsTheLearningSign) {
  const auto layout = GenomeLayout::make(LearningMode::Il, kWeights, 2, kWeightRange, kRateRange);
  EXPECT_EQ(layout.size, 563u);
  EXPECT_TRUE(layout.hasLearningSign);
  EXPECT_EQ(layout.learningSignIndex, 562u);
  EXPECT_FALSE(layout.hasMultipliers);
  EXPECT_FALSE(layout.hasLearningRate);
}

TEST(GenomeLayout, EvoAddsOneMultiplierPerType) {
  const auto layout = GenomeLayout::make(LearningMode::Evo, kWeights, 3, kWeightRange, kRateRange);
  EXPECT_EQ(layout.size, 565u);
  EXPECT_TRUE(layout.hasMultipliers);
  EXPECT_EQ(layout.multiplierIndex, 562u);
  EXPECT_FALSE(layout.hasLearningRate);
  EXPECT_FALSE(layout.hasLearningSign);
}

TEST(GenomeLayout, EvoIlAddsMultipliersThenRateThenSign) {
  const auto layout =
      GenomeLayout::make(LearningMode::EvoIl, kWeights, 2, kWeightRange, kRateRange);
  EXPECT_EQ(layout.size, 566u);
  EXPECT_EQ(layout.multiplierIndex, 562u);
  EXPECT_EQ(layout.learningRateIndex, 564u);
  EXPECT_EQ(layout.learningSignIndex, 565u);
  EXPECT_EQ(layout.ranges[0].min, -1);
  EXPECT_EQ(layout.ranges[563].max, 1);
  EXPECT_EQ(layout.ranges[564].min, 1);
  EXPECT_EQ(layout.ranges[564].max, 1.5);
  EXPECT_EQ(layout.ranges[565].min, -1);
}

TEST(GenomeLayout, ModeNamesRoundTrip) {
  for (auto mode :
       {LearningMode::Baseline, LearningMode::Il, LearningMode::Evo, LearningMode::EvoIl}) {
    EXPECT_EQ(parseLearningMode(learningModeName(mode)), mode);
  }
  EXPECT_THROW(parseLearningMode("lamarck"), std::invalid_argument);
}

TEST(RandomGenes, UniformInRangeWithTheLearningRateAt102) {
  const auto layout =
      GenomeLayout::make(LearningMode::EvoIl, kWeights, 2, kWeightRange, kRateRange);
  Rng rng(3);
  const auto genes = randomGenes(layout, 1.02, false, rng);
  ASSERT_EQ(genes.size(), layout.size);
  double sum = 0;
  for (size_t g = 0; g < layout.weights; ++g) {
    EXPECT_GE(genes[g], -1.0);
    EXPECT_LT(genes[g], 1.0);
    sum += genes[g];
  }
  EXPECT_NEAR(sum / 562.0, 0.0, 0.1);  // mean of U(-1, 1): sd of the mean is 0.024
  EXPECT_EQ(genes[layout.learningRateIndex], 1.02);
  // drawn uniformly when asked to
  const auto drawn = randomGenes(layout, 1.02, true, rng);
  EXPECT_NE(drawn[layout.learningRateIndex], 1.02);
  EXPECT_GE(drawn[layout.learningRateIndex], 1.0);
  EXPECT_LT(drawn[layout.learningRateIndex], 1.5);
}

TEST(Reflection, AtTheUpperBound) {
  EXPECT_DOUBLE_EQ(reflectIntoRange(1.3, {-1, 1}), 0.7);
  EXPECT_DOUBLE_EQ(reflectIntoRange(1.6, {1, 1.5}), 1.4);
}

TEST(Reflection, AtTheLowerBound) {
  EXPECT_DOUBLE_EQ(reflectIntoRange(-1.25, {-1, 1}), -0.75);
  EXPECT_DOUBLE_EQ(reflectIntoRange(0.9, {1, 1.5}), 1.1);
}

TEST(Reflection, RepeatedUntilInside) {
  // 3.5 -> 2 - 3.5 = -1.5 -> -2 + 1.5 = -0.5
  EXPECT_DOUBLE_EQ(reflectIntoRange(3.5, {-1, 1}), -0.5);
  // -5.5 -> -2 + 5.5 = 3.5 -> -0.5 (as above)
  EXPECT_DOUBLE_EQ(reflectIntoRange(-5.5, {-1, 1}), -0.5);
  // inside and on the bounds: unchanged
  EXPECT_EQ(reflectIntoRange(0.25, {-1, 1}), 0.25);
  EXPECT_EQ(reflectIntoRange(1.0, {-1, 1}), 1.0);
  EXPECT_EQ(reflectIntoRange(-1.0, {-1, 1}), -1.0);
}

TEST(Mutation, SmallStepsThatStayInRange) {
  const auto layout =
      GenomeLayout::make(LearningMode::EvoIl, kWeights, 2, kWeightRange, kRateRange);
  std::vector<double> genes(layout.size, 0.0);
  genes[layout.learningRateIndex] = 1.5;  // on the bound: reflection must act
  for (size_t g = 0; g < layout.weights; g += 2) genes[g] = 0.99;
  const auto parent = genes;
  Rng rng(5);
  mutate(genes, layout, 0.1, rng);
  double squares = 0;
  for (size_t g = 0; g < genes.size(); ++g) {
    EXPECT_GE(genes[g], layout.ranges[g].min);
    EXPECT_LE(genes[g], layout.ranges[g].max);
    if (g % 2 == 1 && g < layout.weights)
      squares += (genes[g] - parent[g]) * (genes[g] - parent[g]);
  }
  // the unreflected genes moved with sd about 0.1 (281 samples)
  EXPECT_NEAR(std::sqrt(squares / 281.0), 0.1, 0.015);
  EXPECT_LT(genes[layout.learningRateIndex], 1.5);
}

}  // namespace
}  // namespace swarmsim::medea
