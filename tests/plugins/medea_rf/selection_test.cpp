// selection_test.cpp — roulette weights rf - min(rf) + eps and the draw.
#include "selection.h"

#include <gtest/gtest.h>

#include <vector>

namespace swarmsim::medea {
namespace {

TEST(Roulette, WeightsWithNegativeRf) {
  // min is -1.5: weights 0 + eps, 2 + eps, 3.5 + eps
  const std::vector<double> rf = {-1.5, 0.5, 2.0};
  const auto weights = rouletteWeights(rf, 1e-6);
  ASSERT_EQ(weights.size(), 3u);
  EXPECT_DOUBLE_EQ(weights[0], 1e-6);
  EXPECT_DOUBLE_EQ(weights[1], 2.000001);
  EXPECT_DOUBLE_EQ(weights[2], 3.500001);
}

TEST(Roulette, DrawsInProportionToTheWeights) {
  // probabilities 1e-6 / 5.500003 (about 0), 2.000001 / 5.500003 = 0.3636, 0.6364
  const std::vector<double> rf = {-1.5, 0.5, 2.0};
  Rng rng(9);
  std::vector<int> counts(3, 0);
  const int draws = 100000;
  for (int i = 0; i < draws; ++i) ++counts[rouletteSelect(rf, 1e-6, rng)];
  EXPECT_LE(counts[0], 2);
  EXPECT_NEAR(counts[1] / double(draws), 2.000001 / 5.500003, 0.006);  // 4 sd
  EXPECT_NEAR(counts[2] / double(draws), 3.500001 / 5.500003, 0.006);
}

TEST(Roulette, AllEqualIsUniform) {
  const std::vector<double> rf = {0.3, 0.3, 0.3, 0.3};
  Rng rng(10);
  std::vector<int> counts(4, 0);
  for (int i = 0; i < 40000; ++i) ++counts[rouletteSelect(rf, 0.0, rng)];
  for (int c : counts) EXPECT_NEAR(c / 40000.0, 0.25, 0.01);
}

TEST(Roulette, ASingleCandidateIsAlwaysChosen) {
  const std::vector<double> rf = {-7.0};
  Rng rng(11);
  EXPECT_EQ(rouletteSelect(rf, 1e-6, rng), 0u);
  EXPECT_THROW(rouletteSelect(std::vector<double>{}, 1e-6, rng), std::invalid_argument);
}

}  // namespace
}  // namespace swarmsim::medea
