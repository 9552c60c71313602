// relative_fitness_test.cpp — rf over a neighbourhood, population sd, sd = 0.
#include "relative_fitness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace swarmsim::medea {
namespace {

TEST(RelativeFitness, NeighbourhoodOfThree) {
  // δE = 10, 20, 60: mean 30, population sd = sqrt((400 + 100 + 900) / 3) = 21.6024689947
  const std::vector<double> twentySixty = {20, 60};
  const std::vector<double> tenSixty = {10, 60};
  const std::vector<double> tenTwenty = {10, 20};
  EXPECT_NEAR(relativeFitness(10, twentySixty), -0.9258200998, 1e-9);  // -20 / 21.60
  EXPECT_NEAR(relativeFitness(20, tenSixty), -0.4629100499, 1e-9);     // -10 / 21.60
  EXPECT_NEAR(relativeFitness(60, tenTwenty), 1.3887301497, 1e-9);     //  30 / 21.60
}

TEST(RelativeFitness, TwoRobotsArePlusAndMinusOne) {
  // mean 5, sd 5
  const std::vector<double> zero = {0};
  const std::vector<double> ten = {10};
  EXPECT_DOUBLE_EQ(relativeFitness(10, zero), 1.0);
  EXPECT_DOUBLE_EQ(relativeFitness(0, ten), -1.0);
}

TEST(RelativeFitness, ZeroWhenTheSdIsZero) {
  const std::vector<double> same = {0.1, 0.1};  // the mean of 3 x 0.1 is not exactly 0.1
  EXPECT_EQ(relativeFitness(0.1, same), 0.0);
  const std::vector<double> none;
  EXPECT_EQ(relativeFitness(-3, none), 0.0);
}

TEST(RelativeFitness, WithoutSelf) {
  // sub = {20, 60}: mean 40, population sd 20: (10 - 40) / 20 = -1.5
  const std::vector<double> twentySixty = {20, 60};
  EXPECT_DOUBLE_EQ(relativeFitness(10, twentySixty, {false, false}), -1.5);
  // one neighbour alone has sd 0
  const std::vector<double> twenty = {20};
  EXPECT_EQ(relativeFitness(10, twenty, {false, false}), 0.0);
}

TEST(RelativeFitness, SampleDeviation) {
  // sub = {10, 20, 60}: sample sd = sqrt(1400 / 2) = 26.4575131106: -20 / 26.4575 = -0.7559289
  const std::vector<double> twentySixty = {20, 60};
  EXPECT_NEAR(relativeFitness(10, twentySixty, {true, true}), -0.7559289460, 1e-9);
  // a single value has no sample sd
  EXPECT_EQ(relativeFitness(10, std::vector<double>{}, {true, true}), 0.0);
}

}  // namespace
}  // namespace swarmsim::medea
