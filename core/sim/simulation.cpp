// simulation.cpp — the step as a short list of named phases.
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

namespace swarmsim {

Simulation::Simulation(const Config& config, const WorldParams& params, const Arena& arena,
                       const PluginDescriptor& plugin, RunOutput& output,
                       const std::atomic<int>* stop)
    : params_(params),
      world_(params, arena, params.seed, stop),
      output_(output),
      plugin_(plugin.create(PluginEnv{config, params, params.seed, output})),
      pool_(params.threads),
      neighbours_(static_cast<float>(params.width), static_cast<float>(params.height),
                  params.robotRadius) {
  robotColour_.assign(static_cast<size_t>(params.robotCount), kRobotDefaultColour);
  controllers_.reserve(params.robotCount);
  for (int i = 0; i < params.robotCount; ++i) controllers_.push_back(plugin_->makeController(i));
  pluginControlsRanges_ = plugin_->controlsRanges();
  if (pluginControlsRanges_) {
    const size_t n = static_cast<size_t>(params.robotCount);
    rangeSensors_.resize(n);
    rangeActuators_.resize(n);
    rangeContexts_.resize(n);
  }
}

// controllers and the plugin go before the world they point into
Simulation::~Simulation() {
  controllers_.clear();
  plugin_.reset();
}

void Simulation::start() {
  readsMore_ = world_.ground() != nullptr || world_.carrying();
  editing([this] {
    plugin_->onStart(*this);
    for (Observer* o : observers_) o->onStart(*this);
  });
  world_.editsMade();
}

void Simulation::control(int begin, int end) {
  const int rays = static_cast<int>(params_.rays.size());
  // (the engine enforces the speed limits: limit())
  if (pluginControlsRanges_) {
    // the range's readings and contexts at once, for the plugin (each range its own part of
    // the arrays: ranges run in parallel)
    for (int i = begin; i < end; ++i) {
      rangeSensors_[i] = sensorsOf(i, rays);
      rangeActuators_[i] = Actuators{};
      rangeContexts_[i] = context(i);
    }
    plugin_->controlRange(begin, end, rangeSensors_.data() + begin, rangeActuators_.data() + begin,
                          rangeContexts_.data() + begin);
    for (int i = begin; i < end; ++i) limit(i, rangeActuators_[i]);
    return;
  }
  for (int i = begin; i < end; ++i) {
    const RobotSensors sensors = sensorsOf(i, rays);
    Actuators act;
    RobotContext ctx = context(i);
    controllers_[i]->control(sensors, act, ctx);
    limit(i, act);
  }
}

bool Simulation::sensesInBands() const {
  return pool_.threads() > 1 && world_.sensesInOrder();
}

void Simulation::senseOnThreads() {
  const int n = params_.robotCount;
  if (!sensesInBands()) {
    pool_.parallelFor(n, [this](int b, int e) { world_.sense(b, e); });
    return;
  }
  // a large swarm's threads take bands of cells for the rays (a thread's rays then walk the
  // cells its other rays walk), once every robot's frame is done by index
  pool_.parallelFor(n, [this](int b, int e) { world_.senseFrames(b, e); });
  pool_.parallelFor(n, [this](int b, int e) { world_.senseRaysInOrder(b, e); });
}

void Simulation::startSenseAhead() {
  const int n = params_.robotCount;
  world_.prepareNextSense();
  world_.senseAhead(true);
  aheadHolds_ = true;
  // (only a swarm that senses in bands: step()) every frame first, then the rays in chunks
  // of the cell order taken one by one, by the workers at once and by this thread after the
  // observe phase; each writes its own robots' readings. A chunk of about
  // kSenseAheadChunkRobots robots, and one per thread at least (an empty observe phase leaves
  // every thread its share): each chunk's walk ends with its flights running dry, which
  // chunks of a dozen robots paid at every step
  world_.senseFrames(0, n);
  const int chunks = std::max(pool_.threads(), n / kSenseAheadChunkRobots);
  senseAheadJob_ = [this, n, chunks](int k) {
    world_.senseRaysInOrder(static_cast<int>(static_cast<long>(n) * k / chunks),
                            static_cast<int>(static_cast<long>(n) * (k + 1) / chunks));
  };
  pool_.launch(chunks, senseAheadJob_);
}

void Simulation::joinSenseAhead() {
  if (!pool_.launched()) return;
  pool_.join();
  world_.senseAhead(false);
}

void Simulation::spoilSenseAhead() {
  joinSenseAhead();
  aheadHolds_ = false;
}

void Simulation::controlSwarm() {
  const size_t n = static_cast<size_t>(params_.robotCount);
  swarmActuators_.assign(2 * n, 0.0f);
  swarmController_->control(world_, swarmActuators_.data());
  for (size_t i = 0; i < n; ++i) {
    limit(static_cast<int>(i), Actuators{swarmActuators_[2 * i], swarmActuators_[2 * i + 1]});
  }
}

void Simulation::step() {
  const int n = params_.robotCount;
  // on threads: all of them, or this one alone where that was faster lately (the same bits)
  const bool threaded = pool_.size() > 1;
  if (threaded) {
    const bool all = threadUse_ == ThreadUse::All || threadChooser_.allThreads();
    pool_.setSerial(!all);
    if (all) ++stepsOnAllThreads_;
  }
  // (the step's start on threads: for the choice of the way, and for the hooks' share of the
  // step where a sense ahead is to be decided, which needs threads)
  const Clock::time_point stepStart = threaded ? Clock::now() : Clock::time_point{};
  // (a clock read after each phase when the phases are timed)
  Clock::time_point since = phaseTimes_ != nullptr ? Clock::now() : Clock::time_point{};
  const bool banded = sensesInBands();
  // (whether this step's readings were made beside the last observe phase: the next step's
  // likely are too)
  const bool readAhead = sensedAhead_;
  // sense and control: per robot, in parallel (timed apart on one thread, and when a large
  // swarm senses in bands of its cells); a swarm controller sees every robot's readings at
  // once, on this thread
  if (sensedAhead_) {
    // sensed beside the last observe phase: the readings taken in, then control
    // (timed as control: the sense itself is in the observe phase's time)
    sensedAhead_ = false;
    ++stepsSensedAhead_;
    mark(PhaseTimes::Sense, since);
    if (swarmController_ != nullptr) {
      world_.takeReadingsAhead(0, n);
      controlSwarm();
    } else {
      pool_.parallelFor(n, [this](int b, int e) {
        world_.takeReadingsAhead(b, e);
        control(b, e);
      });
    }
    mark(PhaseTimes::Control, since);
  } else if (swarmController_ != nullptr) {
    senseOnThreads();
    mark(PhaseTimes::Sense, since);
    controlSwarm();
    mark(PhaseTimes::Control, since);
  } else if ((phaseTimes_ != nullptr && pool_.threads() == 1) || banded) {
    senseOnThreads();
    mark(PhaseTimes::Sense, since);
    pool_.parallelFor(n, [this](int b, int e) { control(b, e); });
    mark(PhaseTimes::Control, since);
  } else {
    pool_.parallelFor(n, [this](int b, int e) {
      world_.sense(b, e);
      control(b, e);
    });
    mark(PhaseTimes::Sense, since);
  }
  // move: collisions resolved in rounds, order-independent (the neighbour query of this
  // iteration, if a controller asked already, now holds old positions). A large swarm's
  // turns and proposed positions on the threads, each range its own robots'
  if (banded) {
    pool_.parallelFor(n, [this](int b, int e) { world_.proposeMoves(b, e); });
    world_.resolveMoves();
    // the ray grid's robots by bands of the cell order where the next sense goes by those bands
    // (a thread writes the lines it reads next); where it goes beside the observe phase, whose
    // chunks go to whichever thread comes first, here (mEDEA_rf at 10,000 robots was 3% slower
    // with them on the threads, wander 1-5% faster)
    if (readAhead) {
      world_.gridFollowsMoves();
    } else {
      pool_.parallelFor(n, [this](int b, int e) { world_.gridFollowsMovesInOrder(b, e); });
      world_.gridFollowsMovesLeft();
    }
  } else {
    world_.move();
  }
  neighbours_.positionsMoved();
  mark(PhaseTimes::Move, since);
  // consume: credit, then tell the controller and the observers (a large swarm's claims on
  // the threads, each range its own robots' near lists; the events here, in robot order)
  const auto consumed = [this](const Consumption& c) {
    RobotContext ctx = context(c.robot);
    controllers_[c.robot]->onConsume(c, ctx);
    plugin_->onConsume(c);
    for (Observer* o : observers_) o->onConsume(c);
  };
  if (banded) {
    pool_.parallelFor(n, [this](int b, int e) { world_.claimTokens(b, e); });
    world_.settleClaims(consumed);
  } else {
    world_.consume(consumed);
  }
  // carry: drops, then pick-ups, as the grips ask (nothing without carryable types)
  if (world_.carrying()) {
    world_.carry([this](const CarryEvent& c) {
      RobotContext ctx = context(c.robot);
      controllers_[c.robot]->onCarry(c, ctx);
      plugin_->onCarry(c);
      for (Observer* o : observers_) o->onCarry(c);
    });
  }
  mark(PhaseTimes::Consume, since);
  // world: respawns (seasons follow the iteration number)
  world_.respawn();
  mark(PhaseTimes::Respawn, since);
  // the next iteration's sense on the workers, beside the observe phase: nothing its hooks
  // do changes what sensing reads but their edits, which wait for it and spoil it. (Only a
  // swarm that senses in bands: a small one's threads sense and control their own robots in
  // one pass, which the readings made on the other processor would cost more than the
  // overlap wins, at 100 robots 3.5-3.7 M robot-steps/s against 4.7 M; and, unless told,
  // only when the last step's hooks took an eighth of it or more: an empty observe phase
  // leaves nothing to run beside, and wander at 10,000 robots then lost 7%)
  const bool ahead =
      banded && (senseAhead_ == SenseAhead::Always ||
                 (senseAhead_ == SenseAhead::Auto && 8 * lastHooksNs_ >= lastStepNs_));
  if (ahead) startSenseAhead();
  const Clock::time_point hooksStart = banded ? Clock::now() : Clock::time_point{};
  // observe: world-level logic, then per-epoch hooks; their edits apply at once
  try {
    editing([this] {
      plugin_->onStep(*this);
      for (Observer* o : observers_) o->onStep(*this);
      const int64_t done = world_.iteration() + 1;
      if (done % params_.logEpoch == 0) {
        const int64_t epoch = done / params_.logEpoch;
        plugin_->onEpoch(*this, epoch);
        for (Observer* o : observers_) o->onEpoch(*this, epoch);
      }
    });
  } catch (...) {
    spoilSenseAhead();
    throw;
  }
  if (banded) {
    const Clock::time_point hooksEnd = Clock::now();
    lastHooksNs_ = std::chrono::duration<double, std::nano>(hooksEnd - hooksStart).count();
    lastStepNs_ = std::chrono::duration<double, std::nano>(hooksEnd - stepStart).count();
  }
  joinSenseAhead();
  sensedAhead_ = aheadHolds_;
  aheadHolds_ = false;
  world_.advance();
  mark(PhaseTimes::Observe, since);
  if (phaseTimes_ != nullptr) ++phaseTimes_->steps;
  if (threaded) {
    threadChooser_.stepped(
        std::chrono::duration<double, std::nano>(Clock::now() - stepStart).count());
  }
}

void Simulation::finish() {
  plugin_->onEnd(*this);
  for (Observer* o : observers_) o->onEnd(*this);
}

void Simulation::checkEditsAllowed(const char* edit) const {
  if (!editsAllowed_) {
    throw WorldEditError(std::string(edit) +
                         ": the world is edited from onStart, onStep and onEpoch only");
  }
}

void Simulation::placeToken(int token, float x, float y) {
  checkEditsAllowed("placeToken");
  spoilSenseAhead();
  world_.placeToken(token, x, y);
}

void Simulation::moveToken(int token, float x, float y) {
  checkEditsAllowed("moveToken");
  spoilSenseAhead();
  world_.moveToken(token, x, y);
}

void Simulation::removeToken(int token, int64_t respawnAfter) {
  checkEditsAllowed("removeToken");
  spoilSenseAhead();
  world_.removeToken(token, respawnAfter);
}

void Simulation::setTokenValue(int type, double value) {
  checkEditsAllowed("setTokenValue");
  world_.setTokenValue(type, value);
}

void Simulation::setRespawnDelay(int type, int64_t delay) {
  checkEditsAllowed("setRespawnDelay");
  world_.setRespawnDelay(type, delay);
}

void Simulation::teleportRobot(int robot, float x, float y, float headingDeg) {
  checkEditsAllowed("teleportRobot");
  spoilSenseAhead();
  world_.teleportRobot(robot, x, y, headingDeg);
  neighbours_.positionsMoved();
}

void Simulation::setRobotColour(int robot, uint32_t rgb) {
  checkEditsAllowed("setRobotColour");
  if (robot < 0 || robot >= params_.robotCount) {
    throw WorldEditError("setRobotColour: no robot " + std::to_string(robot) + " (robots 0-" +
                         std::to_string(params_.robotCount - 1) + ")");
  }
  if (rgb > 0xFFFFFFu) {
    throw WorldEditError("setRobotColour: robot " + std::to_string(robot) + ": colour " +
                         std::to_string(rgb) + " is not 0xRRGGBB");
  }
  robotColour_[static_cast<size_t>(robot)] = rgb;
}

void Simulation::stopRun(const std::string& reason) {
  checkEditsAllowed("stopRun");
  if (reason.empty() || reason.find_first_of("\n\r") != std::string::npos) {
    throw WorldEditError("stopRun: the reason must be one line, not empty");
  }
  if (stopReason_.empty()) stopReason_ = reason;
}

void Simulation::neighbors(int robot, float radius, std::vector<int>& out) const {
  const RobotArrays& r = world_.robots();
  neighbours_.query(r.x.data(), r.y.data(), params_.robotCount, world_.iteration(), robot, radius,
                    out);
}

NeighbourLists Simulation::neighbourLists(float radius) const {
  const RobotArrays& r = world_.robots();
  neighbours_.lists(r.x.data(), r.y.data(), params_.robotCount, world_.iteration(), radius,
                    neighbourLists_);
  return neighbourLists_.view();
}

}  // namespace swarmsim
