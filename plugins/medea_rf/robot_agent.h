// robot_agent.h — one robot under mEDEA_rf: its genome, network, learning state and inbox.
//
// The controller side (control, consume) runs in the engine's control and consume phases and
// touches only this robot; the evolution side (endLife, load, inbox) is driven by the plugin's
// single-threaded onStep.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "elman_network.h"
#include "genome.h"
#include "inbox.h"
#include "learning.h"
#include "medea_params.h"
#include "swarmsim/plugin.h"

namespace swarmsim::medea {

// what the whole swarm shares (immutable during the run)
struct SwarmSetup {
  MedeaParams params;
  GenomeLayout layout;
  LearningRule rule;
  NetworkShape shape;

  static SwarmSetup make(const MedeaParams& params);
};

class RobotAgent {
 public:
  // an agent holding GENOME (its iteration-0 genome); its evolution draws come from RNG; its
  // network lives in NETWORKBLOCK (ElmanNetwork's caller's block, which outlives the agent)
  RobotAgent(const SwarmSetup& setup, GenomePtr genome, Rng rng, std::span<float> networkBlock);

  // the control phase: an active robot senses, runs its network, pays E_step and ages by
  // one; a stopped robot stands still and pays nothing
  void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx);
  // the same for COUNT consecutive robots AGENTS[0..COUNT) (at most kGroup), their networks
  // stepped side by side (ElmanNetwork::stepAll): the same bits as each one's control(...);
  // meanwhile the processor is asked for what the next group, UPCOMING[0..UPCOMINGCOUNT)
  // (at most kGroup), reads beyond the agents (networks, multipliers), and for the agents of
  // the group after it, UPCOMING[kGroup..kGroup + FURTHERCOUNT) (a large swarm's all come
  // from memory; a pointer read from an agent not yet fetched held up the whole step)
  static constexpr int kGroup = 8;
  // swarms from this size ask for the agents after the next group too (a smaller swarm's stay
  // in cache, where those requests cost 3% of the control phase)
  static constexpr size_t kFetchAgentsFrom = 2048;
  // swarms from this size ask for the next networks' lines while four step (FETCHNETWORKS); a
  // smaller swarm's networks (2.5 KB each for the study's) stay in the second-level cache,
  // where the requests cost more than they save: at 100 robots the control phase was 7%
  // faster without them (controlInRun/medea_balanced, 11 paired runs), at 1,600 and 10,000
  // robots slower
  static constexpr size_t kFetchNetworksFrom = 1024;
  static void controlGroup(RobotAgent* agents, const RobotSensors* sensors, Actuators* out,
                           RobotContext* ctx, int count, const RobotAgent* upcoming = nullptr,
                           int upcomingCount = 0, int furtherCount = 0,
                           bool fetchNetworks = true);
  // a token was consumed (its value is already in the energy account, which this holds to
  // gEnergyMax): the learning update, or with gLearningValue = step its type kept for
  // learnFromStep
  void consume(const Consumption& event, RobotContext& ctx);
  // gLearningValue = step, at the end of the step (after E_com): the learning update of each
  // token consumed this step, in order, with V_x = ENERGY minus the energy at the step's start
  void learnFromStep(double energy);

  bool active() const { return genome_ != nullptr; }
  const GenomePtr& genome() const { return genome_; }
  // its genome's id (the copy beside the pointer: the swarm's snapshot reads it every step
  // without a read of the genome); only while active
  uint64_t genomeId() const { return genomeId_; }
  int64_t lifetime() const { return lifetime_; }
  uint64_t lives() const { return lives_; }
  // δE: the energy gained minus the energy lost since the genome was loaded (gDeltaEnergy:
  // net, the change of ENERGY, or flows, the change plus what the cap cut off)
  double deltaEnergy(double energy) const {
    const double change = energy - energyAtLoad_;
    return setup_->params.deltaEnergy == DeltaEnergy::Flows ? change + cutByCap_ : change;
  }
  bool diedStarving() const { return diedStarving_; }
  const LearningState& learning() const { return learning_; }
  Inbox& inbox() { return inbox_; }
  const Inbox& inbox() const { return inbox_; }
  Rng& rng() { return rng_; }

  // end of life: the genome is removed and the robot stops (its inbox stays)
  void endLife(bool starved);
  // a new life with GENOME: lifetime 0, δE 0, learning and context reset, inbox emptied;
  // ENERGY is refilled to the start energy when the last life ended with energy <= 0, or
  // when it is <= 0 now (a life that ended by age, then paid for receptions while waiting):
  // a life never starts with energy <= 0; with gEnergyAtLoad = start it is refilled always
  void load(GenomePtr genome, double& energy);
  // the life counter for the next genome id
  uint64_t nextLife() { return ++lives_; }

 private:
  void startLife(GenomePtr genome, double energy);
  // control() in parts: the status, the age and the network's inputs (false, and standing
  // still, for a robot without a genome); the actuators and E_step from the network's OUTPUTS
  bool beginControl(const RobotSensors& sensors, Actuators& out, RobotContext& ctx);
  void endControl(const float* outputs, Actuators& out, RobotContext& ctx);

  const SwarmSetup* setup_;
  GenomePtr genome_;
  uint64_t genomeId_ = 0;
  ElmanNetwork network_;
  LearningState learning_;
  Rng rng_;
  int64_t lifetime_ = 0;
  uint64_t lives_ = 0;
  double energyAtLoad_ = 0;
  double cutByCap_ = 0;            // energy the cap cut off this life
  double energyAtStepStart_ = 0;   // before this step's E_step
  std::vector<int32_t> consumed_;  // gLearningValue = step: the types consumed this step
  bool diedStarving_ = false;
  int networkRays_ = 0;  // the rays the network reads (two inputs each)
  Inbox inbox_;
};

}  // namespace swarmsim::medea
