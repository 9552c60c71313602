// medea_plugin_test.cpp — mEDEA_rf at swarm level on a small test world (no engine).
#include "medea_plugin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "energy.h"
#include "medea_test_world.h"

namespace swarmsim::medea {
namespace {

using testing::testParams;
using testing::TestWorld;

constexpr double kStart = 500;
// a_rx + a_tx + a_tx_amp * 100^2: one new genome over 100 px, paid by both sides together
constexpr double kReceive = 0.0305;
constexpr double kSend100 = 0.01379 + 0.000614 * 10000;

double stepCostOf(const Actuators& a) {
  return stepCost(EnergyCosts{}, a.translation, a.rotation, 2, 30);
}

TEST(MedeaPlugin, EveryRobotStartsActiveWithARandomGenome) {
  TestWorld world(testParams(3), "gLearningMode = evo_il\n", "start");
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(world.energy()[r], kStart);
    const RobotAgent& a = world.plugin->agent(r);
    ASSERT_TRUE(a.active());
    EXPECT_EQ(a.genome()->genes.size(), 566u);
    EXPECT_EQ(a.genome()->id, genomeId(r, 0));
    EXPECT_EQ(a.genome()->genes[564], 1.02);  // LR gene starts at gInitialLearningRate
  }
  EXPECT_NE(world.plugin->agent(0).genome()->genes[0], world.plugin->agent(1).genome()->genes[0]);
}

TEST(MedeaPlugin, AnIsolatedRobotDoesNotBroadcast) {
  TestWorld world(testParams(2), "", "isolated");
  world.place(0, 100, 100);
  world.place(1, 900, 900);
  world.step();
  for (int r = 0; r < 2; ++r) {
    EXPECT_TRUE(world.plugin->agent(r).inbox().empty());
    // only E_step was paid
    EXPECT_NEAR(world.energy()[r], kStart - stepCostOf(world.last[static_cast<size_t>(r)]), 1e-12);
    EXPECT_EQ(world.plugin->agent(r).lifetime(), 1);
  }
}

TEST(MedeaPlugin, APairExchangesGenomesAndPaysOnlyForNewOnes) {
  TestWorld world(testParams(2), "", "pair");
  world.place(0, 100, 100);
  world.place(1, 200, 100);  // 100 px apart
  world.step();
  const double cost0 = stepCostOf(world.last[0]), cost1 = stepCostOf(world.last[1]);
  // each received the other's genome and sent its own: a_rx + a_tx + a_tx_amp * 100^2
  EXPECT_NEAR(world.energy()[0], kStart - cost0 - kReceive - kSend100, 1e-9);
  EXPECT_NEAR(world.energy()[1], kStart - cost1 - kReceive - kSend100, 1e-9);
  ASSERT_EQ(world.plugin->agent(0).inbox().size(), 1u);
  EXPECT_EQ(world.plugin->agent(0).inbox().genome(0)->id, genomeId(1, 0));
  // rf of two robots is +1 for the one with more δE (= -E_step), -1 for the other
  const double rfOf1 = world.plugin->agent(0).inbox().rf()[0];
  EXPECT_EQ(rfOf1, cost1 < cost0 ? 1.0 : cost1 > cost0 ? -1.0 : 0.0);
  // again: the genomes are not new, so only E_step is paid
  const double before0 = world.energy()[0];
  world.step();
  EXPECT_NEAR(world.energy()[0], before0 - stepCostOf(world.last[0]), 1e-9);
  EXPECT_EQ(world.plugin->agent(0).inbox().size(), 1u);
}

TEST(MedeaPlugin, EveryNeighbourModePaysEveryStep) {
  TestWorld world(testParams(2), "gCommunicationCost = every-neighbour\n", "everyone");
  world.place(0, 100, 100);
  world.place(1, 200, 100);
  world.step();
  const double before0 = world.energy()[0];
  world.step();
  EXPECT_NEAR(world.energy()[0], before0 - stepCostOf(world.last[0]) - kReceive - kSend100, 1e-9);
}

TEST(MedeaPlugin, RelativeFitnessOfANeighbourhoodOfThree) {
  TestWorld world(testParams(3), "", "rf3");
  world.place(0, 100, 100);
  world.place(1, 150, 100);
  world.place(2, 100, 150);
  // δE = 10, 20, 60 (set directly; no control step, so no E_step)
  world.energy()[0] = kStart + 10;
  world.energy()[1] = kStart + 20;
  world.energy()[2] = kStart + 60;
  world.plugin->onStep(world);
  // robot 0 holds (1, rf -10 / 21.6025) and (2, rf 30 / 21.6025), in sender order
  const Inbox& inbox = world.plugin->agent(0).inbox();
  ASSERT_EQ(inbox.size(), 2u);
  EXPECT_EQ(inbox.genome(0)->id, genomeId(1, 0));
  EXPECT_NEAR(inbox.rf()[0], -0.4629100499, 1e-9);
  EXPECT_EQ(inbox.genome(1)->id, genomeId(2, 0));
  EXPECT_NEAR(inbox.rf()[1], 1.3887301497, 1e-9);
  EXPECT_NEAR(world.plugin->agent(1).inbox().rf()[0], -0.9258200998, 1e-9);  // robot 0's
}

TEST(MedeaPlugin, ARobotDiesWaitsReceivesAndRestartsWithTheStartEnergy) {
  TestWorld world(testParams(3), "gLearningMode = il\n", "restart");
  world.place(0, 100, 100);
  world.place(1, 900, 900);
  world.place(2, 950, 900);
  // robot 0 runs out of energy: its life ends, nobody is in range, so it waits
  world.energy()[0] = -1;
  world.step();
  const double afterDeath = world.energy()[0];  // -1 - this step's E_step
  const RobotAgent& zero = world.plugin->agent(0);
  EXPECT_FALSE(zero.active());
  EXPECT_TRUE(zero.diedStarving());
  // waiting: status Stopped, no movement, no E_step
  world.step();
  EXPECT_EQ(world.status()[0], RobotStatus::Stopped);
  EXPECT_EQ(world.last[0].translation, 0.0f);
  EXPECT_EQ(world.last[0].rotation, 0.0f);
  EXPECT_EQ(world.energy()[0], afterDeath);
  EXPECT_FALSE(zero.active());
  // robots 1 and 2 come within range: robot 0 receives both genomes (paying 2 a_rx), loads one
  world.place(0, 925, 950);
  world.step();
  ASSERT_TRUE(zero.active());
  EXPECT_EQ(world.energy()[0], kStart);  // refilled: the last life ended with energy <= 0
  EXPECT_EQ(zero.genome()->id, genomeId(0, 1));
  EXPECT_EQ(zero.lifetime(), 0);
  EXPECT_EQ(zero.deltaEnergy(world.energy()[0]), 0.0);
  EXPECT_TRUE(zero.inbox().empty());
  EXPECT_FALSE(zero.learning().known(0));
  // the new genome is a small mutation of one parent's
  double closest = 1e9;
  for (int parent : {1, 2}) {
    const auto& genes = world.plugin->agent(parent).genome()->genes;
    double largest = 0;
    for (size_t g = 0; g < genes.size(); ++g) {
      largest = std::max(largest, std::fabs(genes[g] - zero.genome()->genes[g]));
    }
    closest = std::min(closest, largest);
  }
  EXPECT_LT(closest, 0.7);  // 563 genes with sd 0.1: the largest step is about 0.35
  // active again from the next iteration: it pays E_step
  world.step();
  EXPECT_EQ(world.status()[0], RobotStatus::Active);
  EXPECT_LT(world.energy()[0], kStart);
}

TEST(MedeaPlugin, AnOldRobotKeepsItsEnergyWhenItLoads) {
  TestWorld world(testParams(2), "gMaxLifetime = 2\n", "age");
  world.place(0, 100, 100);
  world.place(1, 200, 100);
  world.step();  // lifetime 1, genomes exchanged
  world.step();  // lifetime 2
  const double before = world.energy()[0];
  world.step();  // lifetime 3 > 2: both lives end; both inboxes hold the other's genome
  const double paid = stepCostOf(world.last[0]);
  const RobotAgent& zero = world.plugin->agent(0);
  ASSERT_TRUE(zero.active());
  EXPECT_EQ(zero.genome()->id, genomeId(0, 1));
  EXPECT_NEAR(world.energy()[0], before - paid, 1e-9);  // not refilled
  EXPECT_EQ(zero.lifetime(), 0);
}

TEST(MedeaPlugin, ALifeNeverStartsWithEnergyAtOrBelowZero) {
  // a life that ended by age, its energy then spent on receptions while waiting: the load
  // refills it as after a death by energy loss
  TestWorld world(testParams(1), "", "refill");
  RobotAgent& zero = world.plugin->agent(0);
  const GenomePtr parent = zero.genome();
  zero.endLife(false);
  double energy = -0.0305;
  zero.load(parent, energy);
  EXPECT_EQ(energy, kStart);
  // with energy left, it keeps it
  zero.endLife(false);
  energy = 12.5;
  zero.load(parent, energy);
  EXPECT_EQ(energy, 12.5);
}

TEST(MedeaPlugin, TheEnergyCapHoldsTokensBack) {
  TestWorld world(testParams(1), "gEnergyMax = 800\n", "cap");
  world.consumeNext(0, 0, 625);
  world.step();
  // 500 - E_step + 625 held to 800
  EXPECT_EQ(world.energy()[0], 800.0);
  EXPECT_EQ(world.plugin->agent(0).deltaEnergy(world.energy()[0]), 300.0);
}

// the type-0 multiplier of a lone il robot after it consumed a +625 token in its first step, V_min
// and V_max starting at -1000 and 1000 (so the step is 0.02 LS V / 2000), with V_x by
// gLearningValue (VALUE: "token" or "step"); its E_step into PAID
double multiplierAfterOneToken(const std::string& value, double& paid, double& before) {
  TestWorld world(testParams(1),
                  "gLearningMode = il\ngLearningValue = " + value +
                      "\ngLearningValueMinStart = -1000\ngLearningValueMaxStart = 1000\n",
                  "value_" + value);
  world.consumeNext(0, 0, 625);
  world.step();
  const LearningState& learning = world.plugin->agent(0).learning();
  paid = stepCostOf(world.last[0]);
  // (il: the initial multiplier drawn when the token was met; undo the step to find it)
  const double v = value == "token" ? 625.0 : 625.0 - paid;
  before = learning.multiplier(0) - learning.learningSign() * 0.02 * v / 2000.0;
  EXPECT_NEAR(learning.lastValue(0), v, 1e-9);
  EXPECT_EQ(learning.maxValue(), 1000.0);
  return learning.multiplier(0);
}

TEST(MedeaPlugin, LearningValueIsTheTokenOrTheWholeStep) {
  double paidToken = 0, paidStep = 0, beforeToken = 0, beforeStep = 0;
  const double token = multiplierAfterOneToken("token", paidToken, beforeToken);
  const double step = multiplierAfterOneToken("step", paidStep, beforeStep);
  // the same robot, stream and first step either way: the same initial multiplier, and the
  // step's V_x is 625 minus that step's E_step (no neighbours: no E_com)
  EXPECT_EQ(paidToken, paidStep);
  EXPECT_NEAR(beforeToken, beforeStep, 1e-12);
  EXPECT_GT(paidStep, 0.5);
  EXPECT_NE(token, step);
  EXPECT_NEAR(std::fabs(token - step), 0.02 * paidStep / 2000.0, 1e-12);
}

TEST(MedeaParams, RejectsACapBelowTheStartEnergyAndCrossedValueBounds) {
  MedeaParams p;
  p.energy.cap = 400;
  EXPECT_THROW(p.check(), ConfigError);
  p.energy.cap = 500;
  EXPECT_NO_THROW(p.check());
  p.valueMinStart = 1;
  p.valueMaxStart = 0;
  EXPECT_THROW(p.check(), ConfigError);
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MedeaPlugin, EpochRowsHoldTheMeansOfTheLearningGenes) {
  // evo_il: the last three columns are the means of LR, of the LS sign and of the LS gene
  TestWorld world(testParams(3), "gLearningMode = evo_il\n", "gene_means");
  for (int r = 0; r < 3; ++r) world.place(r, 100.0f + 300.0f * static_cast<float>(r), 500);
  for (int t = 0; t < 10; ++t) world.step();
  world.plugin->onEpoch(world, 1);
  double rate = 0, sign = 0, gene = 0;
  const GenomeLayout& layout = world.plugin->setup().layout;
  for (int r = 0; r < 3; ++r) {
    const std::vector<double>& genes = world.plugin->agent(r).genome()->genes;
    rate += genes[layout.learningRateIndex] / 3;
    sign += (genes[layout.learningSignIndex] < 0 ? -1.0 : 1.0) / 3;
    gene += genes[layout.learningSignIndex] / 3;
  }
  std::istringstream lines(readFile(world.testOutput().dir() / "epochs.csv"));
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  std::vector<std::string> cells;
  std::stringstream cellsOf(row);
  for (std::string cell; std::getline(cellsOf, cell, ',');) cells.push_back(cell);
  ASSERT_GE(cells.size(), 3u);
  EXPECT_NEAR(std::stod(cells[cells.size() - 3]), rate, 1e-12);
  EXPECT_NEAR(std::stod(cells[cells.size() - 2]), sign, 1e-12);
  EXPECT_NEAR(std::stod(cells[cells.size() - 1]), gene, 1e-12);
  EXPECT_NE(sign, gene);
}

TEST(MedeaPlugin, EpochRowsCountTokensLivesAndLoads) {
  TestWorld world(testParams(2), "gLearningMode = evo\n", "epochs");
  world.place(0, 100, 100);
  world.place(1, 900, 900);
  // epoch 1: nothing collected: the ratio is empty, not 0
  for (int t = 0; t < 10; ++t) world.step();
  world.plugin->onEpoch(world, 1);
  // epoch 2: two positive tokens and one negative, one life ended by energy
  world.plugin->onConsume({0, 0, 5, 625, 10});
  world.plugin->onConsume({1, 0, 6, 625, 10});
  world.plugin->onConsume({1, 1, 7, -400, 10});
  world.energy()[1] = -5;
  for (int t = 0; t < 10; ++t) world.step();
  world.plugin->onEpoch(world, 2);
  world.plugin->onEnd(world);

  const std::string text = readFile(world.testOutput().dir() / "epochs.csv");
  std::istringstream lines(text);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(header,
            "iteration,epoch,season,positive_type,positive_tokens,negative_tokens,"
            "total_token_ratio,active_robots,mean_energy,mean_delta_e,lives_ended_energy,"
            "lives_ended_age,genomes_loaded,mean_initial_multiplier_0,"
            "mean_initial_multiplier_1,mean_learning_rate,mean_learning_sign,"
            "mean_learning_sign_gene");
  EXPECT_EQ(first.rfind("10,1,0,0,0,0,,2,", 0), 0u) << first;
  // epoch 2: 2 positive, 1 negative, ratio 2/3, one robot active, one life ended by energy
  EXPECT_EQ(second.rfind("20,2,0,0,2,1,0.6666666666666666,1,", 0), 0u) << second;
  EXPECT_NE(second.find(",1,0,0,"), std::string::npos) << second;  // ended: energy 1, age 0
  // evo has multiplier genes but no LR or LS: the last two cells are empty
  EXPECT_EQ(second.substr(second.size() - 2), ",,");

  const std::string seasons = readFile(world.testOutput().dir() / "seasons.csv");
  EXPECT_EQ(seasons,
            "season,start_iteration,end_iteration,positive_type,positive_tokens,"
            "negative_tokens,normalised_p_minus_n\n0,0,19,0,2,1,0.3333333333333333\n");
  const auto& results = world.testOutput().results;
  ASSERT_TRUE(results.at("total_token_ratio").has_value());
  EXPECT_DOUBLE_EQ(*results.at("total_token_ratio"), 2.0 / 3.0);
  EXPECT_EQ(*results.at("lives_ended_energy"), 1.0);
}

TEST(MedeaPlugin, SameSeedSameSwarm) {
  // two worlds with the same seed, robots moving the same way: identical energies and genomes
  auto run = [](const std::string& name) {
    TestWorld world(testParams(12), "gLearningMode = evo_il\ngMaxLifetime = 30\n", name, 77);
    for (int t = 0; t < 300; ++t) {
      for (int r = 0; r < 12; ++r) {
        const float angle = 0.05f * static_cast<float>(t) + static_cast<float>(r);
        world.place(r, 300 + 120 * std::cos(angle) + 10 * static_cast<float>(r),
                    300 + 80 * std::sin(angle));
      }
      world.step();
    }
    std::vector<double> state;
    for (int r = 0; r < 12; ++r) {
      state.push_back(world.energy()[r]);
      const RobotAgent& a = world.plugin->agent(r);
      state.push_back(a.active() ? static_cast<double>(a.genome()->id) : -1.0);
      state.push_back(a.active() ? a.genome()->genes[3] : 0.0);
    }
    return state;
  };
  EXPECT_EQ(run("same_a"), run("same_b"));
}

// the exchange receiver by receiver (a large swarm's) gives what sender by sender gives, to
// the bit: energies, genomes, every inbox's entries in order and their rf, step by step,
// through lives that end and load, in both inbox keyings and both ways of paying
TEST(MedeaPlugin, ReceiverByReceiverExchangesLikeSenderBySender) {
  for (const std::string keys : {"", "gInboxKey = sender\ngCommunicationCost = every-neighbour\n"}) {
    const std::string properties = "gLearningMode = evo_il\ngMaxLifetime = 25\n" + keys;
    const int n = 40;
    TestWorld bySender(testParams(n), properties, "order_s", 91);
    TestWorld byReceiver(testParams(n), properties, "order_r", 91);
    byReceiver.plugin->setReceiverOrderFrom(0);
    int offered = 0;
    for (int t = 0; t < 200; ++t) {
      for (TestWorld* world : {&bySender, &byReceiver}) {
        // robots circling in two groups, crossing each other's range; some eat now and then
        for (int r = 0; r < n; ++r) {
          const float angle = 0.03f * static_cast<float>(t) * (r % 2 == 0 ? 1.0f : -1.0f) +
                              static_cast<float>(r);
          world->place(r, 400 + 150 * std::cos(angle) + 3 * static_cast<float>(r),
                       400 + 120 * std::sin(angle));
          if ((t * 7 + r * 3) % 23 == 0) world->consumeNext(r, r % 2, r % 2 == 0 ? 625 : -400);
        }
        world->step();
      }
      for (int r = 0; r < n; ++r) {
        ASSERT_EQ(bySender.energy()[r], byReceiver.energy()[r]) << "step " << t << " robot " << r;
        const RobotAgent& a = bySender.plugin->agent(r);
        const RobotAgent& b = byReceiver.plugin->agent(r);
        ASSERT_EQ(a.active(), b.active());
        if (a.active()) {
          ASSERT_EQ(a.genome()->id, b.genome()->id);
        }
        ASSERT_EQ(a.inbox().size(), b.inbox().size()) << "step " << t << " robot " << r;
        for (size_t e = 0; e < a.inbox().size(); ++e) {
          ASSERT_EQ(a.inbox().genome(e)->id, b.inbox().genome(e)->id);
          ASSERT_EQ(a.inbox().rf()[e], b.inbox().rf()[e]);
        }
        offered += static_cast<int>(a.inbox().size());
      }
    }
    EXPECT_GT(offered, 1000);  // inboxes held genomes all along
    uint64_t loads = 0;
    for (int r = 0; r < n; ++r) loads += bySender.plugin->agent(r).lives();
    EXPECT_GT(loads, 20u);  // lives ended and loaded
  }
}

// the control phase two robots at a time (controlRange, the networks side by side) gives
// every robot the actuators, energy, status and network state robot-by-robot control gives,
// to the bit, however the robots are cut into ranges (the engine's threads), with robots that
// die and wait in the pairs
TEST(MedeaPlugin, RangesOfRobotsControlLikeRobotByRobot) {
  const std::string properties = "gLearningMode = evo_il\ngMaxLifetime = 25\n";
  TestWorld single(testParams(9), properties, "single", 5);
  TestWorld ranges(testParams(9), properties, "ranges", 5);
  ASSERT_TRUE(ranges.plugin->controlsRanges());
  const std::vector<std::vector<int>> cuts = {{}, {1}, {4}, {2, 3, 8}, {5, 6}};
  Rng draw(11);
  int stopped = 0;
  for (int t = 0; t < 200; ++t) {
    // every robot its own readings (tokens of both types, walls, robots, nothing)
    std::vector<std::vector<RayHit>> hits(9);
    for (auto& robot : hits) {
      for (int k = 0; k < 8; ++k) {
        const auto kind = static_cast<HitKind>(draw.below(4));
        robot.push_back(RayHit{static_cast<float>(draw.uniform() * 196), kind,
                               kind == HitKind::Token ? static_cast<int32_t>(draw.below(2)) : -1,
                               static_cast<int32_t>(draw.below(50))});
      }
    }
    // (a row of robots in range of each other, but robots 4 and 7 alone: once their first
    // life ends they wait, with no one to hear)
    for (int r = 0; r < 9; ++r) {
      const float px = 200 + 40 * static_cast<float>(r) + static_cast<float>(t % 7);
      const float py = r == 4 ? 900.0f : r == 7 ? 20.0f : 300.0f;
      single.place(r, px, py);
      ranges.place(r, px, py);
    }
    single.seeEach(hits);
    ranges.seeEach(hits);
    single.step();
    ranges.step(cuts[static_cast<size_t>(t) % cuts.size()]);
    for (int r = 0; r < 9; ++r) {
      const size_t i = static_cast<size_t>(r);
      ASSERT_EQ(std::memcmp(&single.last[i], &ranges.last[i], sizeof(Actuators)), 0)
          << "step " << t << ", robot " << r;
      ASSERT_EQ(std::memcmp(&single.energy()[r], &ranges.energy()[r], sizeof(double)), 0)
          << "step " << t << ", robot " << r;
      ASSERT_EQ(single.status()[r], ranges.status()[r]) << "step " << t << ", robot " << r;
      stopped += single.status()[r] == RobotStatus::Stopped ? 1 : 0;
    }
  }
  // (robots did wait for genomes in the pairs, so both paths of a pair ran)
  EXPECT_GT(stopped, 0);
}

TEST(MedeaPlugin, ARayMeetsATokenType) {
  // il: a ray on a type-1 token gives m_1 its initial value (uniform draw) at first sight
  TestWorld world(testParams(1), "gLearningMode = il\n", "sight");
  std::vector<RayHit> hits(8, RayHit{196, HitKind::Nothing, -1, -1});
  world.step();
  EXPECT_FALSE(world.plugin->agent(0).learning().known(1));
  hits[2] = RayHit{50, HitKind::Token, 1, 17};
  world.see(hits);
  world.step();
  const LearningState& learning = world.plugin->agent(0).learning();
  EXPECT_TRUE(learning.known(1));
  EXPECT_FALSE(learning.known(0));
  EXPECT_GE(learning.multiplier(1), -1.0);
  EXPECT_LE(learning.multiplier(1), 1.0);
}

TEST(MedeaPlugin, OneSeasonsRowPerSeason) {
  WorldParams params = testParams(1);
  params.seasonLength = 5;
  TestWorld world(params, "", "seasons");
  // iterations 0..11: season 0 = 0..4 (type 0 positive), 1 = 5..9 (type 1), 2 = 10..11
  for (int t = 0; t < 12; ++t) {
    if (t == 1 || t == 3) world.plugin->onConsume({0, 0, 0, 625, t});
    if (t == 4) world.plugin->onConsume({0, 1, 0, -400, t});
    if (t == 6) world.plugin->onConsume({0, 0, 0, -400, t});
    world.step();
  }
  world.plugin->onEnd(world);
  EXPECT_EQ(readFile(world.testOutput().dir() / "seasons.csv"),
            "season,start_iteration,end_iteration,positive_type,positive_tokens,"
            "negative_tokens,normalised_p_minus_n\n"
            "0,0,4,0,2,1,0.3333333333333333\n"
            "1,5,9,1,0,1,-1\n"
            "2,10,11,0,0,0,\n");
  // the end window (10000 iterations) covers this whole run: 2 positive tokens of 4
  EXPECT_DOUBLE_EQ(*world.testOutput().results.at("end_total_token_ratio"), 0.5);
}

TEST(MedeaParams, RejectsALayoutWithoutSixteenInputs) {
  WorldParams params = testParams(2);
  params.rays.pop_back();
  const Config config = testing::medeaConfig("");
  try {
    MedeaParams::from(config, params);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gSensorLayout"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("7 rays"), std::string::npos) << e.what();
  }
}

TEST(MedeaParams, RejectsAnEmptyGeneRange) {
  const Config config = testing::medeaConfig("gGeneMin = 1\ngGeneMax = 1\n");
  EXPECT_THROW(MedeaParams::from(config, testParams(2)), ConfigError);
  const Config rate = testing::medeaConfig("gLearningRateMin = 1.6\n");
  EXPECT_THROW(MedeaParams::from(rate, testParams(2)), ConfigError);
  const Config start = testing::medeaConfig("gLearningMode = evo_il\ngInitialLearningRate = 0.9\n");
  EXPECT_THROW(MedeaParams::from(start, testParams(2)), ConfigError);
}

TEST(MedeaParams, EveryKeyHasADoc) {
  for (const KeyDecl& key : medeaKeys()) {
    EXPECT_FALSE(key.doc.empty()) << key.name;
    EXPECT_TRUE(key.defaultText.has_value()) << key.name;
  }
}

}  // namespace
}  // namespace swarmsim::medea
