// relative_fitness_test.cpp — rf over a neighbourhood, population sd, sd = 0; eight at once.
#include "relative_fitness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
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

// robots laid out as relativeFitnessBatch takes them: eight to a group, neighbour j of lane l
// at base + 8j + l (the slots past a lane's neighbours hold GARBAGE, as the plugin's may)
struct Batch {
  std::vector<double> self, size, heard;
  std::vector<int32_t> base{0};
  void add(const std::vector<std::vector<double>>& neighbours, const std::vector<double>& own,
           double garbage) {
    for (size_t first = 0; first < own.size(); first += kRfLanes) {
      size_t depth = 0;
      for (size_t k = first; k < first + kRfLanes && k < own.size(); ++k) {
        depth = std::max(depth, neighbours[k].size());
      }
      const size_t at = heard.size();
      heard.resize(at + kRfLanes * depth, garbage);
      for (size_t l = 0; l < kRfLanes; ++l) {
        const size_t k = first + l;
        self.push_back(k < own.size() ? own[k] : 0.0);
        size.push_back(k < own.size() ? static_cast<double>(neighbours[k].size()) : 0.0);
        if (k >= own.size()) continue;
        for (size_t j = 0; j < neighbours[k].size(); ++j) {
          heard[at + kRfLanes * j + l] = neighbours[k][j];
        }
      }
      base.push_back(static_cast<int32_t>(heard.size()));
    }
  }
  std::vector<double> rf(RfOptions options) const {
    std::vector<double> out(self.size(), -7.0);
    relativeFitnessBatch(self.data(), size.data(), base.data(), base.size() - 1, heard.data(),
                         options, out.data());
    return out;
  }
};

uint64_t bitsOf(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

TEST(RelativeFitnessBatch, TheHandWorkedNeighbourhoods) {
  // the three robots of NeighbourhoodOfThree, the pair of TwoRobots, equal values, and a
  // robot alone (no neighbours: rf 0): two groups, the second with three empty lanes
  const std::vector<std::vector<double>> heard = {
      {20, 60}, {10, 60},  {10, 20},        {0}, {10}, {0.1, 0.1}, {7, 7, 7}, {20},
      {},       {1, 2, 3}, {4, 5, 6, 7, 8}, {9}, {1}};
  const std::vector<double> own = {10, 20, 60, 10, 0, 0.1, 7, 10, 5, 2, 6, 9, 1};
  Batch batch;
  batch.add(heard, own, 1e300);
  const std::vector<double> rf = batch.rf({});
  EXPECT_NEAR(rf[0], -0.9258200998, 1e-9);
  EXPECT_NEAR(rf[1], -0.4629100499, 1e-9);
  EXPECT_NEAR(rf[2], 1.3887301497, 1e-9);
  EXPECT_DOUBLE_EQ(rf[3], 1.0);
  EXPECT_DOUBLE_EQ(rf[4], -1.0);
  EXPECT_EQ(rf[5], 0.0);
  EXPECT_EQ(rf[6], 0.0);
  EXPECT_EQ(rf[8], 0.0);
  EXPECT_EQ(rf[9], 0.0);   // 2 is the mean of 1, 2, 2, 3
  EXPECT_EQ(rf[11], 0.0);  // 9 and 9
  EXPECT_EQ(rf[12], 0.0);  // 1 and 1
  for (size_t k = own.size(); k < rf.size(); ++k) EXPECT_EQ(rf[k], 0.0) << k;
  // without self: {20} alone has sd 0, {20, 60} gives (10 - 40) / 20
  const std::vector<double> noSelf = batch.rf({false, false});
  EXPECT_DOUBLE_EQ(noSelf[0], -1.5);
  EXPECT_EQ(noSelf[7], 0.0);
  // sample sd: sqrt(1400 / 2)
  EXPECT_NEAR(batch.rf({true, true})[0], -0.7559289460, 1e-9);
  // robots without neighbours only (a group of no values at all)
  Batch alone;
  alone.add(std::vector<std::vector<double>>(9), std::vector<double>(9, 3.0), 0.0);
  for (const double value : alone.rf({})) EXPECT_EQ(value, 0.0);
}

TEST(RelativeFitnessBatch, TheSameBitsAsRobotByRobot) {
  // random neighbourhoods of 0..20 values (repeats, zeros of both signs, ties with the robot's
  // own value and wide magnitudes), behind garbage slots of every kind, under every option
  std::mt19937_64 rng(20170715);
  std::uniform_int_distribution<int> sizeOf(0, 20), kind(0, 9);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double garbage[] = {0.0, -0.0, 1e308, -1e308, std::nan("")};
  for (int round = 0; round < 40; ++round) {
    const size_t robots = 1 + static_cast<size_t>(round) * 7 % 61;
    std::vector<std::vector<double>> heard(robots);
    std::vector<double> own(robots);
    for (size_t k = 0; k < robots; ++k) {
      const double scale = std::pow(10.0, static_cast<double>(kind(rng) - 4));
      own[k] = kind(rng) == 0 ? -0.0 : std::round(normal(rng) * 8) * scale;
      heard[k].resize(static_cast<size_t>(sizeOf(rng)));
      for (double& v : heard[k]) {
        const int which = kind(rng);
        v = which == 0 ? own[k] : which == 1 ? 0.0 : which == 2 ? -0.0 : normal(rng) * scale;
      }
      if (kind(rng) == 0) heard[k].assign(heard[k].size(), own[k]);
    }
    Batch batch;
    batch.add(heard, own, garbage[round % 5]);
    for (const RfOptions options : {RfOptions{true, false}, RfOptions{true, true},
                                    RfOptions{false, false}, RfOptions{false, true}}) {
      const std::vector<double> rf = batch.rf(options);
      for (size_t k = 0; k < robots; ++k) {
        const double expected = relativeFitness(own[k], heard[k], options);
        ASSERT_EQ(bitsOf(rf[k]), bitsOf(expected))
            << "round " << round << " robot " << k << ": " << rf[k] << " vs " << expected;
      }
    }
  }
}

}  // namespace
}  // namespace swarmsim::medea
