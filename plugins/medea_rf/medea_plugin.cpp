// medea_plugin.cpp — the swarm-level half of mEDEA_rf: lives, broadcasts, loads and logs.
#include "medea_plugin.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "energy.h"
#include "relative_fitness.h"
#include "selection.h"

namespace swarmsim::medea {

namespace {

// the controller the engine calls: forwards to the robot's agent, which the plugin owns
class MedeaController : public Controller {
 public:
  explicit MedeaController(RobotAgent& agent) : agent_(agent) {}
  void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) override {
    agent_.control(sensors, out, ctx);
  }
  void onConsume(const Consumption& event, RobotContext& ctx) override {
    agent_.consume(event, ctx);
  }

 private:
  RobotAgent& agent_;
};

LogSetup logSetup(const PluginEnv& env, const MedeaParams& params) {
  LogSetup setup;
  setup.dir = env.output.dir();
  setup.tokenTypes = params.tokenTypes;
  setup.seasonLength = params.seasonLength;
  setup.maxIterations = params.maxIterations;
  setup.endWindow = params.endWindow;
  return setup;
}

// swarms from this size prefetch their inboxes in the exchange (smaller ones stay in cache),
// this many receivers ahead
constexpr size_t kPrefetchRobots = 2048;
constexpr size_t kPrefetchAhead = 16;

}  // namespace

MedeaPlugin::MedeaPlugin(const PluginEnv& env)
    : setup_(std::make_unique<const SwarmSetup>(
          SwarmSetup::make(MedeaParams::from(env.config, env.world)))),
      log_(logSetup(env, setup_->params)) {
  // iteration 0: every robot holds a random genome, drawn from its own stream
  const MedeaParams& p = setup_->params;
  const size_t block = ElmanNetwork::blockFloats(setup_->shape);
  networkBlocks_.assign(block * static_cast<size_t>(p.robots), 0.0f);
  agents_.reserve(static_cast<size_t>(p.robots));
  for (int robot = 0; robot < p.robots; ++robot) {
    Rng rng = Rng::stream(env.seed, StreamKind::PluginWorld, static_cast<uint64_t>(robot));
    auto genome = std::make_shared<Genome>();
    genome->id = genomeId(robot, 0);
    genome->genes =
        randomGenes(setup_->layout, p.initialLearningRate, p.randomInitialLearningRate, rng);
    agents_.emplace_back(
        *setup_, std::move(genome), rng,
        std::span<float>(networkBlocks_).subspan(block * static_cast<size_t>(robot), block));
  }
  const size_t robots = static_cast<size_t>(p.robots);
  snapshot_.resize(robots);
  sentCursor_.resize(robots);
  paidStart_.resize(robots + 1);
  cost_.resize(robots);
  // (room for every robot, and the last group's empty lanes)
  const size_t lanes = (robots + kRfLanes - 1) / kRfLanes * kRfLanes;
  rfRobot_.resize(robots);
  rfSelf_.resize(lanes);
  rfSize_.resize(lanes);
  rfBase_.resize(lanes / kRfLanes + 1);
  rfValue_.resize(lanes);
}

std::unique_ptr<Controller> MedeaPlugin::makeController(int robot) {
  return std::make_unique<MedeaController>(agent(robot));
}

void MedeaPlugin::controlRange(int begin, int end, const RobotSensors* sensors, Actuators* out,
                               RobotContext* ctx) {
  // (groups of consecutive robots, a shorter one last; what a robot gets does not depend on
  // its group)
  const int group = RobotAgent::kGroup;
  const int further = agents_.size() >= RobotAgent::kFetchAgentsFrom ? group : 0;
  const bool fetchNetworks = agents_.size() >= RobotAgent::kFetchNetworksFrom;
  for (int i = begin; i < end; i += group) {
    const int k = i - begin, next = i + group;
    RobotAgent::controlGroup(&agent(i), sensors + k, out + k, ctx + k, std::min(group, end - i),
                             agents_.data() + std::min(next, end), std::clamp(end - next, 0, group),
                             std::clamp(end - next - group, 0, further), fetchNetworks);
  }
}

void MedeaPlugin::onStart(WorldView& world) {
  // every robot starts its first life with the start energy
  double* energy = world.energy();
  for (int robot = 0; robot < world.robotCount(); ++robot) {
    energy[robot] = setup_->params.startEnergy;
  }
}

void MedeaPlugin::onConsume(const Consumption& event) {
  log_.tokenCollected(steps_, event.value);
}

void MedeaPlugin::onStep(WorldView& world) {
  double* energy = world.energy();
  endLives(energy);
  exchangeGenomes(world);
  if (setup_->params.learningValue == LearningValue::Step) {
    for (size_t robot = 0; robot < agents_.size(); ++robot)
      agents_[robot].learnFromStep(energy[robot]);
  }
  endLives(energy);
  loadGenomes(energy);
  ++steps_;
}

void MedeaPlugin::endLives(double* energy) {
  const int64_t maxLifetime = setup_->params.maxLifetime;
  const size_t robots = agents_.size();
  for (size_t robot = 0; robot < robots; ++robot) {
    RobotAgent& a = agents_[robot];
    if (!a.active()) continue;
    const bool starved = energy[robot] <= 0;
    if (!starved && a.lifetime() <= maxLifetime) continue;
    log_.lifeEnded(starved, a.deltaEnergy(energy[robot]));
    a.endLife(starved);
  }
}

void MedeaPlugin::exchangeGenomes(WorldView& world) {
  const double* energy = world.energy();
  const size_t robots = agents_.size();

  // the snapshot every broadcast of this step is computed from
  // (with each robot's own genome id, which its inbox refuses; none while inactive)
  for (size_t robot = 0; robot < robots; ++robot) {
    const RobotAgent& a = agents_[robot];
    Snapshot& own = snapshot_[robot];
    own.delta = a.active() ? a.deltaEnergy(energy[robot]) : 0.0;
    own.id = a.active() ? a.genomeId() : kNoGenome;
    own.genome = nullptr;
  }

  // a swarm that stays in cache sender by sender; a larger one receiver by receiver (the same
  // offers in the same order, the same sums: the same bits)
  if (robots < receiverOrderFrom_) {
    exchangeBySender(world);
  } else {
    exchangeByReceiver(world);
  }
}

void MedeaPlugin::findBroadcasts(const NeighbourLists& lists) {
  // each active robot's active robots in range, their δE one after the other (every one's
  // written, only the active ones' kept: no branch on a coin flip), for those that have any:
  // eight broadcasters side by side, broadcaster k's j-th at heardDelta_[base + 8j + k % 8]
  // where base is its group's start (each group as deep as its longest)
  const size_t robots = agents_.size();
  size_t broadcasters = 0;
  int32_t base = 0, depth = 0;
  rfBase_[0] = 0;
  for (size_t robot = 0; robot < robots; ++robot) {
    if (!snapshot_[robot].active()) continue;
    const std::span<const int32_t> inRange = lists.of(static_cast<int>(robot));
    const size_t lane = broadcasters % kRfLanes;
    const size_t room = static_cast<size_t>(base) + kRfLanes * (inRange.size() + 1);
    if (heardDelta_.size() < room) heardDelta_.resize(2 * room);
    double* const heard = heardDelta_.data() + base + lane;
    int32_t count = 0;
    for (const int32_t other : inRange) {
      const Snapshot& them = snapshot_[static_cast<size_t>(other)];
      heard[kRfLanes * static_cast<size_t>(count)] = them.delta;
      count += them.active() ? 1 : 0;
    }
    if (count == 0) continue;
    rfRobot_[broadcasters] = static_cast<int32_t>(robot);
    rfSelf_[broadcasters] = snapshot_[robot].delta;
    rfSize_[broadcasters] = count;
    depth = std::max(depth, count);
    if (lane == kRfLanes - 1) {
      base += kRfLanes * depth;
      depth = 0;
      rfBase_[(broadcasters + 1) / kRfLanes] = base;
    }
    ++broadcasters;
  }
  // the last group's empty lanes
  const size_t groups = (broadcasters + kRfLanes - 1) / kRfLanes;
  for (size_t k = broadcasters; k < groups * kRfLanes; ++k) {
    rfSelf_[k] = 0.0;
    rfSize_[k] = 0.0;
  }
  if (broadcasters % kRfLanes != 0) rfBase_[groups] = base + kRfLanes * depth;
  // their rf, all at once; each broadcasts its genome with it
  relativeFitnessBatch(rfSelf_.data(), rfSize_.data(), rfBase_.data(), groups, heardDelta_.data(),
                       setup_->params.rf, rfValue_.data());
  for (size_t k = 0; k < broadcasters; ++k) {
    const size_t robot = static_cast<size_t>(rfRobot_[k]);
    snapshot_[robot].genome = &agents_[robot].genome();
    snapshot_[robot].rf = rfValue_[k];
  }
}

void MedeaPlugin::exchangeBySender(WorldView& world) {
  const MedeaParams& p = setup_->params;
  const float* x = world.x();
  const float* y = world.y();
  double* energy = world.energy();
  const float range = static_cast<float>(p.communicationRange);
  const bool payEveryone = p.communicationCost == CommunicationCost::EveryNeighbour;
  const bool bySender = p.inboxKey == InboxKey::Sender;
  const size_t robots = agents_.size();

  for (size_t robot = 0; robot < robots; ++robot) cost_[robot] = 0.0;
  // every robot's robots in range at once (ascending within each: one call a step instead of
  // a query per sender, which from kPairwiseRobots robots each collected and sorted its own)
  const NeighbourLists lists = world.neighbourLists(range);
  findBroadcasts(lists);
  for (size_t sender = 0; sender < robots; ++sender) {
    // an active robot with an active robot in range offers (genome, rf) to every robot in
    // range; paid transmissions cost both sides
    const Snapshot& from = snapshot_[sender];
    if (from.genome == nullptr) continue;
    const GenomePtr& genome = *from.genome;
    const uint64_t id = from.id;
    const double rf = from.rf;
    for (const int32_t other : lists.of(static_cast<int>(sender))) {
      const size_t receiver = static_cast<size_t>(other);
      Inbox& inbox = agents_[receiver].inbox();
      const uint64_t own = snapshot_[receiver].id;
      const bool stored = bySender ? inbox.offerFromSender(genome, id, rf, own, sender)
                                   : inbox.offer(genome, id, rf, own);
      if (!stored && !payEveryone) continue;
      const double dx = static_cast<double>(x[sender]) - static_cast<double>(x[receiver]);
      const double dy = static_cast<double>(y[sender]) - static_cast<double>(y[receiver]);
      cost_[receiver] += receiveCost(p.energy);
      cost_[sender] += transmitCost(p.energy, std::sqrt(dx * dx + dy * dy));
    }
  }

  // E_com, all at once
  for (size_t robot = 0; robot < robots; ++robot) energy[robot] -= cost_[robot];
}

void MedeaPlugin::exchangeByReceiver(WorldView& world) {
  const MedeaParams& p = setup_->params;
  const float* x = world.x();
  const float* y = world.y();
  double* energy = world.energy();
  const float range = static_cast<float>(p.communicationRange);
  const bool payEveryone = p.communicationCost == CommunicationCost::EveryNeighbour;
  const bool bySender = p.inboxKey == InboxKey::Sender;
  const size_t robots = agents_.size();

  // every robot's robots in range at once (ascending within each); the relation is symmetric
  // (the same squared distance both ways), so a robot's list is both whom it sends to and
  // whom it hears. An active robot with an active robot in range broadcasts, with rf over
  // itself and those
  const NeighbourLists lists = world.neighbourLists(range);
  const std::span<const int32_t> listStart = lists.start, ids = lists.ids;
  findBroadcasts(lists);

  // the offers, receiver by receiver (each inbox taken up once, its senders ascending: the
  // same offers in the same order as sender by sender, which sent every step's offers to
  // inboxes all over the memory of a large swarm). Which copies are paid is kept by the
  // receiver's list (paidHeard_), and each paid copy as (sender, receiver), in receiver order
  // (paidCopies_: few, with gCommunicationCost = new-genome, where most offers repeat a genome)
  const size_t pairs = ids.size();
  if (paidHeard_.size() < pairs) paidHeard_.resize(2 * pairs);
  paidCopies_.clear();
  // (a large swarm's inboxes are out of cache by the next step: each is asked for ahead, its
  // hints and heads kPrefetchAhead receivers ahead, the hinted entries half as far; the same
  // results either way)
  const bool prefetch = robots >= kPrefetchRobots;
  for (size_t receiver = 0; receiver < robots; ++receiver) {
    if (prefetch) {
      const size_t far = receiver + kPrefetchAhead, near = receiver + kPrefetchAhead / 2;
      if (far < robots) agents_[far].inbox().prefetchSelf();
      if (near < robots) {
        const Inbox& ahead = agents_[near].inbox();
        for (size_t k = static_cast<size_t>(listStart[near]);
             k < static_cast<size_t>(listStart[near + 1]); ++k) {
          const size_t sender = static_cast<size_t>(ids[k]);
          ahead.prefetchEntry(bySender ? sender : snapshot_[sender].id);
        }
      }
    }
    Inbox& inbox = agents_[receiver].inbox();
    const uint64_t own = snapshot_[receiver].id;
    for (size_t k = static_cast<size_t>(listStart[receiver]);
         k < static_cast<size_t>(listStart[receiver + 1]); ++k) {
      const size_t sender = static_cast<size_t>(ids[k]);
      const Snapshot& from = snapshot_[sender];
      uint8_t paid = 0;
      if (from.genome != nullptr) {
        // (a broadcasting robot is active: its own id is its genome's, read from the
        // snapshot, not from the genome)
        const bool stored = bySender ? inbox.offerFromSender(*from.genome, from.id, from.rf, own,
                                                             sender)
                                     : inbox.offer(*from.genome, from.id, from.rf, own);
        paid = stored || payEveryone ? 1 : 0;
        if (paid != 0) {
          paidCopies_.push_back({static_cast<int32_t>(sender), static_cast<int32_t>(receiver)});
        }
      }
      paidHeard_[k] = paid;
    }
  }

  // each sender's paid copies, its receivers ascending (a stable counting sort of the copies
  // by sender: receiver order within each)
  const size_t copies = paidCopies_.size();
  if (paidTo_.size() < copies) paidTo_.resize(2 * copies);
  std::fill(paidStart_.begin(), paidStart_.end(), 0);
  for (const PaidCopy& copy : paidCopies_) ++paidStart_[static_cast<size_t>(copy.sender) + 1];
  for (size_t robot = 0; robot < robots; ++robot) paidStart_[robot + 1] += paidStart_[robot];
  sentCursor_.assign(paidStart_.begin(), paidStart_.end() - 1);
  for (const PaidCopy& copy : paidCopies_) {
    paidTo_[static_cast<size_t>(sentCursor_[static_cast<size_t>(copy.sender)]++)] = copy.receiver;
  }

  // E_com, all at once; each robot's sum taken in the order sender by sender gave it (the
  // receptions from lower senders, its own transmissions to its receivers ascending, the
  // receptions from higher senders), so the same bits
  const double rx = receiveCost(p.energy);
  for (size_t robot = 0; robot < robots; ++robot) {
    const size_t begin = static_cast<size_t>(listStart[robot]);
    const size_t end = static_cast<size_t>(listStart[robot + 1]);
    double cost = 0.0;
    size_t k = begin;
    for (; k < end && static_cast<size_t>(ids[k]) < robot; ++k) {
      if (paidHeard_[k]) cost += rx;
    }
    for (int32_t c = paidStart_[robot]; c < paidStart_[robot + 1]; ++c) {
      const size_t receiver = static_cast<size_t>(paidTo_[static_cast<size_t>(c)]);
      const double dx = static_cast<double>(x[robot]) - static_cast<double>(x[receiver]);
      const double dy = static_cast<double>(y[robot]) - static_cast<double>(y[receiver]);
      cost += transmitCost(p.energy, std::sqrt(dx * dx + dy * dy));
    }
    for (; k < end; ++k) {
      if (paidHeard_[k]) cost += rx;
    }
    energy[robot] -= cost;
  }
}

void MedeaPlugin::loadGenomes(double* energy) {
  const MedeaParams& p = setup_->params;
  const size_t robots = agents_.size();
  for (size_t robot = 0; robot < robots; ++robot) {
    RobotAgent& a = agents_[robot];
    if (a.active() || a.inbox().empty()) continue;
    // roulette wheel on rf, then Gaussian mutation with reflection
    const size_t entry = rouletteSelect(a.inbox().rf(), p.rouletteEpsilon, a.rng());
    auto genome = std::make_shared<Genome>();
    genome->genes = a.inbox().genome(entry)->genes;
    mutate(genome->genes, setup_->layout, p.mutationSigma, a.rng());
    genome->id = genomeId(static_cast<int>(robot), a.nextLife());
    a.load(std::move(genome), energy[robot]);
    log_.genomeLoaded();
  }
}

SwarmSample MedeaPlugin::sample(WorldView& world) const {
  const GenomeLayout& layout = setup_->layout;
  const double* energy = world.energy();
  SwarmSample s;
  // sums over the robots holding a genome
  double energySum = 0, rateSum = 0, signSum = 0, signGeneSum = 0;
  std::vector<double> multiplierSum(static_cast<size_t>(layout.tokenTypes), 0.0);
  for (size_t robot = 0; robot < agents_.size(); ++robot) {
    const RobotAgent& a = agents_[robot];
    if (!a.active()) continue;
    ++s.activeRobots;
    energySum += energy[robot];
    const std::vector<double>& genes = a.genome()->genes;
    if (layout.hasMultipliers) {
      for (size_t t = 0; t < multiplierSum.size(); ++t) {
        multiplierSum[t] += genes[layout.multiplierIndex + t];
      }
    }
    if (layout.hasLearningRate) rateSum += genes[layout.learningRateIndex];
    if (layout.hasLearningSign) {
      signSum += genes[layout.learningSignIndex] < 0 ? -1.0 : 1.0;
      signGeneSum += genes[layout.learningSignIndex];
    }
  }
  // means; empty when no robot is active or the variant lacks the gene
  s.meanMultiplier.assign(multiplierSum.size(), std::nullopt);
  if (s.activeRobots == 0) return s;
  const double n = static_cast<double>(s.activeRobots);
  s.meanEnergy = energySum / n;
  if (layout.hasMultipliers) {
    for (size_t t = 0; t < multiplierSum.size(); ++t) s.meanMultiplier[t] = multiplierSum[t] / n;
  }
  if (layout.hasLearningRate) s.meanLearningRate = rateSum / n;
  if (layout.hasLearningSign) {
    s.meanLearningSign = signSum / n;
    s.meanLearningSignGene = signGeneSum / n;
  }
  return s;
}

void MedeaPlugin::onEpoch(WorldView& world, int64_t epoch) {
  log_.endEpoch(epoch, steps_ - 1, sample(world));
}

void MedeaPlugin::onEnd(WorldView& world) {
  log_.finish(steps_ - 1, world.output());
}

}  // namespace swarmsim::medea
