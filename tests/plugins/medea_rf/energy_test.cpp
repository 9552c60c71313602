// energy_test.cpp — E_step and E_com with numbers worked by hand.
#include "energy.h"

#include <gtest/gtest.h>

namespace swarmsim::medea {
namespace {

const EnergyCosts kCosts;  // 0.5, a_rx 0.0305, a_tx 0.01379, a_tx_amp 0.000614

TEST(StepCost, StandingStillPaysTheBase) {
  EXPECT_DOUBLE_EQ(stepCost(kCosts, 0, 0, 2, 30), 0.5);
}

TEST(StepCost, FullSpeedBothWays) {
  // 0.5 + (30/30 + 2/2) / 4 = 1.0
  EXPECT_DOUBLE_EQ(stepCost(kCosts, 2, 30, 2, 30), 1.0);
  EXPECT_DOUBLE_EQ(stepCost(kCosts, -2, -30, 2, 30), 1.0);
}

TEST(StepCost, PartialSpeedsUseAbsoluteValues) {
  // 0.5 + (15/30 + 1/2) / 4 = 0.75
  EXPECT_DOUBLE_EQ(stepCost(kCosts, -1, 15, 2, 30), 0.75);
  // 0.5 + (7.5/30 + 2/2) / 4 = 0.5 + 1.25 / 4 = 0.8125
  EXPECT_DOUBLE_EQ(stepCost(kCosts, 2, -7.5, 2, 30), 0.8125);
  // 0.5 + (0 + 0.5/2) / 4 = 0.5625
  EXPECT_DOUBLE_EQ(stepCost(kCosts, 0.5, 0, 2, 30), 0.5625);
}

TEST(StepCost, SignedSpeedsWhenAsked) {
  EnergyCosts signedCosts;
  signedCosts.absoluteSpeeds = false;
  // 0.5 + (-15/30 + 2/2) / 4 = 0.625 (absolute: 0.5 + (0.5 + 1) / 4 = 0.875)
  EXPECT_DOUBLE_EQ(stepCost(signedCosts, 2, -15, 2, 30), 0.625);
  EXPECT_DOUBLE_EQ(stepCost(kCosts, 2, -15, 2, 30), 0.875);
  // backwards and turning right at full speed: 0.5 + (-1 - 1) / 4 = 0
  EXPECT_DOUBLE_EQ(stepCost(signedCosts, -2, -30, 2, 30), 0.0);
}

TEST(EnergyCap, HoldsEnergyToTheCapWhenThereIsOne) {
  EXPECT_DOUBLE_EQ(capped(kCosts, 1e6), 1e6);  // gEnergyMax = 0: no cap
  EnergyCosts cap;
  cap.cap = 600;
  EXPECT_DOUBLE_EQ(capped(cap, 1125), 600);
  EXPECT_DOUBLE_EQ(capped(cap, 599.5), 599.5);
  EXPECT_DOUBLE_EQ(capped(cap, -3), -3);
}

TEST(CommunicationCost, KnownTransmissions) {
  // a robot that receives 2 new genomes and sends to receivers 10 px and 100 px away:
  // 2 * 0.0305 + (0.01379 + 0.000614 * 100) + (0.01379 + 0.000614 * 10000)
  // = 0.061 + 0.07519 + 6.15379 = 6.28998
  const double total =
      2 * receiveCost(kCosts) + transmitCost(kCosts, 10) + transmitCost(kCosts, 100);
  EXPECT_NEAR(total, 6.28998, 1e-12);
  EXPECT_NEAR(transmitCost(kCosts, 0), 0.01379, 1e-15);
  // at the communication range, 128 px: 0.01379 + 0.000614 * 16384 = 0.01379 + 10.059776
  EXPECT_NEAR(transmitCost(kCosts, 128), 10.073566, 1e-12);
}

}  // namespace
}  // namespace swarmsim::medea
