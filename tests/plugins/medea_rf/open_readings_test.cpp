// open_readings_test.cpp — the swarm-level readings the paper leaves open: what δE counts under
// an energy cap (gDeltaEnergy), what an inbox entry is (gInboxKey) and a life's energy at load
// (gEnergyAtLoad), on the small test world.
#include <gtest/gtest.h>

#include <string>

#include "energy.h"
#include "medea_plugin.h"
#include "medea_test_world.h"

namespace swarmsim::medea {
namespace {

using testing::testParams;
using testing::TestWorld;

double stepCostOf(const Actuators& a) {
  return stepCost(EnergyCosts{}, a.translation, a.rotation, 2, 30);
}

TEST(OpenReadings, DeltaEnergyUnderACapIsTheNetChangeOrTheFlows) {
  // a +625 token in the first step, held to a cap of 800:
  //   energy 500 - E_step + 625 = 1125 - E_step, held to 800: the cap cuts 325 - E_step
  //   net:   800 - 500 = 300
  //   flows: 625 gained - E_step lost = 625 - E_step (the cut is not a loss)
  for (const std::string mode : {"net", "flows"}) {
    TestWorld world(testParams(1), "gEnergyMax = 800\ngDeltaEnergy = " + mode + "\n",
                    "delta_" + mode);
    world.consumeNext(0, 0, 625);
    world.step();
    const double paid = stepCostOf(world.last[0]);
    EXPECT_EQ(world.energy()[0], 800.0);
    const double delta = world.plugin->agent(0).deltaEnergy(world.energy()[0]);
    EXPECT_NEAR(delta, mode == "net" ? 300.0 : 625.0 - paid, 1e-9) << mode;
    // a second step without a token: both lose that step's E_step
    world.step();
    const double after = world.plugin->agent(0).deltaEnergy(world.energy()[0]);
    EXPECT_NEAR(after, delta - stepCostOf(world.last[0]), 1e-9) << mode;
  }
}

TEST(OpenReadings, FlowsNeedACap) {
  MedeaParams p;
  p.deltaEnergy = DeltaEnergy::Flows;
  EXPECT_THROW(p.check(), ConfigError);
  p.energy.cap = 800;
  EXPECT_NO_THROW(p.check());
}

// robot 0's inbox after robot 1, its neighbour, died and sent the genome of its next life
// (KEY: gInboxKey), and what robot 0 paid for receiving that genome into RECEIVED
Inbox inboxAfterANewLife(const std::string& key, double& received) {
  TestWorld world(testParams(2), "gInboxKey = " + key + "\n", "inbox_" + key);
  world.place(0, 100, 100);
  world.place(1, 200, 100);
  world.step();  // each stores the other's genome
  world.energy()[1] = -1;
  world.step();  // robot 1 dies, and loads robot 0's genome (mutated) at once
  EXPECT_EQ(world.plugin->agent(1).genome()->id, genomeId(1, 1));
  const double before = world.energy()[0];
  world.step();  // robot 1 sends its new genome
  received = before - world.energy()[0] - stepCostOf(world.last[0]);
  return world.plugin->agent(0).inbox();
}

TEST(OpenReadings, AnInboxEntryIsAGenomeOrASender) {
  double byGenomePaid = 0, bySenderPaid = 0;
  const Inbox byGenome = inboxAfterANewLife("genome", byGenomePaid);
  const Inbox bySender = inboxAfterANewLife("sender", bySenderPaid);
  // by genome: robot 1's two genomes are two entries
  ASSERT_EQ(byGenome.size(), 2u);
  EXPECT_EQ(byGenome.genome(0)->id, genomeId(1, 0));
  EXPECT_EQ(byGenome.genome(1)->id, genomeId(1, 1));
  // by sender: the new genome replaced the old one in robot 1's entry
  ASSERT_EQ(bySender.size(), 1u);
  EXPECT_EQ(bySender.genome(0)->id, genomeId(1, 1));
  // either way the new genome was stored, so robot 0 paid a_rx for it, and a_tx + a_tx_amp d^2
  // (100 px) for the genome it sent to robot 1, also new to robot 1's emptied inbox
  const double expected = 0.0305 + 0.01379 + 0.000614 * 10000;
  EXPECT_NEAR(byGenomePaid, expected, 1e-9);
  EXPECT_NEAR(bySenderPaid, expected, 1e-9);
}

TEST(OpenReadings, ALoadKeepsTheEnergyOrRefillsItAlways) {
  // two robots whose lives end by age (gMaxLifetime = 2) in the third step, each loading the
  // other's genome at once: robot 0 holds 500 - (three E_step) - the first step's E_com
  for (const std::string mode : {"keep", "start"}) {
    TestWorld world(testParams(2), "gMaxLifetime = 2\ngEnergyAtLoad = " + mode + "\n",
                    "load_" + mode);
    world.place(0, 100, 100);
    world.place(1, 200, 100);
    world.step();
    world.step();
    const double before = world.energy()[0];
    world.step();
    ASSERT_EQ(world.plugin->agent(0).genome()->id, genomeId(0, 1));
    const double kept = before - stepCostOf(world.last[0]);
    EXPECT_LT(kept, 500.0);
    EXPECT_NEAR(world.energy()[0], mode == "keep" ? kept : 500.0, 1e-9) << mode;
    EXPECT_EQ(world.plugin->agent(0).deltaEnergy(world.energy()[0]), 0.0);
  }
}

TEST(OpenReadings, TheKeysParseToTheirOptions) {
  const Config config = testing::medeaConfig(
      "gLearningUpdateValue = consumed\ngMultiplierClamp = false\n"
      "gInitialMultiplierDraw = load\ngInboxKey = sender\ngDeltaEnergy = flows\n"
      "gEnergyMax = 900\ngEnergyAtLoad = start\ngLearningSign = gene\n");
  const MedeaParams p = MedeaParams::from(config, testParams(2));
  EXPECT_TRUE(p.learning.updateByConsumedValue);
  EXPECT_FALSE(p.learning.clamp);
  EXPECT_TRUE(p.learning.meetAllAtLoad);
  EXPECT_EQ(p.inboxKey, InboxKey::Sender);
  EXPECT_EQ(p.deltaEnergy, DeltaEnergy::Flows);
  EXPECT_EQ(p.energyAtLoad, EnergyAtLoad::Start);
  EXPECT_TRUE(p.learning.signIsGene);
  const MedeaParams defaults = MedeaParams::from(testing::medeaConfig(""), testParams(2));
  EXPECT_FALSE(defaults.learning.updateByConsumedValue);
  EXPECT_TRUE(defaults.learning.clamp);
  EXPECT_FALSE(defaults.learning.meetAllAtLoad);
  EXPECT_EQ(defaults.inboxKey, InboxKey::Genome);
  EXPECT_EQ(defaults.deltaEnergy, DeltaEnergy::Net);
  EXPECT_EQ(defaults.energyAtLoad, EnergyAtLoad::Keep);
  EXPECT_FALSE(defaults.learning.signIsGene);
}

}  // namespace
}  // namespace swarmsim::medea
