// medea_plugin.h — mEDEA_rf (MODEL.md §7) with individual learning (§8) as a swarmsim plugin.
//
// Order of effects within iteration t (deterministic, independent of robot order and of the
// number of threads):
//   control  (engine, maybe parallel) each robot with a genome senses, runs its network, pays
//            E_step and ages by one; a robot without one stands still (status Stopped)
//   consume  (engine) token values are credited (held to gEnergyMax); the robot's learning
//            state and the epoch / season counts see each token
//   onStep   (single-threaded)
//     1. lives end: every robot with lifetime > gMaxLifetime or energy <= 0 loses its genome
//     2. snapshot: who is active and every active robot's δE, taken before any exchange
//     3. broadcast: each active robot with at least one other active robot within
//        gCommunicationRange computes rf over itself and those robots (from the snapshot) and
//        offers (genome, rf) to every robot in range, active or not. Offers reach inboxes in
//        ascending sender index (the only order-sensitive thing: the order of inbox entries).
//     4. E_com: each side of a paid transmission pays (gCommunicationCost), all at once;
//        with gLearningValue = step, each active robot then learns from the tokens it
//        consumed this step, V_x = its energy change over the whole step
//     5. lives end again for robots that E_com left with energy <= 0
//     6. load: every robot without a genome and with a non-empty inbox draws an entry by
//        roulette wheel, mutates it and starts a new life (active from t + 1)
//   onEpoch  one epochs.csv row, both CSV files rewritten
// Random draws: evolution (initial genomes, selection, mutation) from the robot's own stream
// Rng::stream(seed, PluginWorld, robot); il's initial multipliers from ctx.rng.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "robot_agent.h"
#include "swarm_log.h"
#include "swarmsim/plugin.h"

namespace swarmsim::medea {

class MedeaPlugin : public Plugin {
 public:
  explicit MedeaPlugin(const PluginEnv& env);

  std::unique_ptr<Controller> makeController(int robot) override;
  // the control phase in groups of robots (RobotAgent::controlGroup: four networks side by
  // side), the same bits as robot by robot
  bool controlsRanges() const override { return true; }
  void controlRange(int begin, int end, const RobotSensors* sensors, Actuators* out,
                    RobotContext* ctx) override;
  void onStart(WorldView& world) override;
  void onConsume(const Consumption& event) override;
  void onStep(WorldView& world) override;
  void onEpoch(WorldView& world, int64_t epoch) override;
  void onEnd(WorldView& world) override;

  const SwarmSetup& setup() const { return *setup_; }
  RobotAgent& agent(int robot) { return agents_[static_cast<size_t>(robot)]; }
  const SwarmLog& log() const { return log_; }
  // iterations whose onStep has run
  int64_t steps() const { return steps_; }
  // swarms from this size exchange receiver by receiver (default kReceiverOrderRobots; the
  // same results either way, which a test checks by changing it)
  static constexpr size_t kReceiverOrderRobots = 1024;
  void setReceiverOrderFrom(size_t robots) { receiverOrderFrom_ = robots; }

 private:
  void endLives(double* energy);
  void exchangeGenomes(WorldView& world);
  // the broadcasts and E_com from the snapshot: sender by sender (each sender's offers to its
  // robots in range, ascending), or receiver by receiver (each inbox's offers at once, its
  // senders ascending; the costs summed per robot in the order sender by sender adds them)
  void exchangeBySender(WorldView& world);
  // the step's broadcasters: every active robot with an active robot in its LISTS, with its
  // rf over itself and those (from the snapshot), into the snapshot's genome and rf
  void findBroadcasts(const NeighbourLists& lists);
  void exchangeByReceiver(WorldView& world);
  void loadGenomes(double* energy);
  SwarmSample sample(WorldView& world) const;

  std::unique_ptr<const SwarmSetup> setup_;  // agents point into it: never moves
  // every robot's network block, robot by robot in one allocation (the agents' networks live
  // in it: declared before them, so it outlives them): a control phase reads the networks as
  // one stream, wherever the heap would have put 10,000 separate blocks (which at 10,000 robots
  // made the control phase up to 10% slower, by where they landed)
  std::vector<float, LineAligned<float>> networkBlocks_;
  std::vector<RobotAgent> agents_;
  SwarmLog log_;
  int64_t steps_ = 0;
  // scratch buffers reused every step (no allocation on the per-step path once grown)
  // the broadcasters' rf (relativeFitnessBatch's groups): each one's index, own δE and count
  // of active robots in range, each group's start in heardDelta_ (their δE), the rf found
  std::vector<int32_t> rfRobot_;
  std::vector<double> rfSelf_;
  std::vector<double> rfSize_;
  std::vector<int32_t> rfBase_;
  std::vector<double> heardDelta_;
  std::vector<double> rfValue_;
  // the step's snapshot, per robot: what its neighbours read of it, in one place (a large
  // swarm's offers read a sender's at random, two to a cache line)
  struct Snapshot {
    double delta = 0;           // δE (0 while inactive)
    uint64_t id = kNoGenome;    // its genome's id (its inbox refuses it); kNoGenome: inactive
    double rf = 0;              // its rf, while it broadcasts
    const GenomePtr* genome = nullptr;  // its agent's genome while it broadcasts, else null
    bool active() const { return id != kNoGenome; }
  };
  // (no genome's id: genomeId puts the robot, below 2^24, above bit 40)
  static constexpr uint64_t kNoGenome = ~uint64_t{0};
  std::vector<Snapshot> snapshot_;
  std::vector<double> cost_;  // E_com, sender by sender
  size_t receiverOrderFrom_ = kReceiverOrderRobots;
  // for each pair of WorldView::neighbourLists's (robot i and one of its robots in range),
  // whether the copy i heard from it was paid
  std::vector<uint8_t> paidHeard_;
  // the step's paid copies in receiver order, then each sender's receivers ascending
  // (paidTo_[paidStart_[s] .. paidStart_[s + 1]); sentCursor_: each sender's next slot)
  struct PaidCopy {
    int32_t sender, receiver;
  };
  std::vector<PaidCopy> paidCopies_;
  std::vector<int32_t> paidTo_;
  std::vector<int32_t> paidStart_;
  std::vector<int32_t> sentCursor_;
};

}  // namespace swarmsim::medea
