// simulation.h — one run: the world, the plugin's controllers and observers, the step loop.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/parallel.h"
#include "sim/thread_use.h"
#include "spatial/robot_neighbours.h"
#include "swarmsim/plugin.h"
#include "world/world.h"

namespace swarmsim {

// where a step's time goes: nanoseconds spent in each phase, summed over the steps timed
// (Simulation::setPhaseTimes; the whole-run benchmark's --phases)
struct PhaseTimes {
  enum Phase { Sense, Control, Move, Consume, Respawn, Observe, kCount };
  static constexpr std::array<const char*, kCount> kNames = {"sense",   "control", "move",
                                                             "consume", "respawn", "observe"};
  std::array<double, kCount> ns{};
  int64_t steps = 0;
};

// a controller of the whole swarm at once (the Python module's batched controller): once per
// step, after every robot has sensed, control() fills ACTUATORS, robots x 2 (translation,
// rotation; zeros on entry), on the thread that steps. The engine clamps them as it does a
// Controller's; the plugin's controllers are not asked
class SwarmController {
 public:
  virtual ~SwarmController() = default;
  virtual void control(const World& world, float* actuators) = 0;
};

class Simulation final : public WorldView {
 public:
  // builds the world (placement) and the plugin with one controller per robot; throws
  // ConfigError on bad input (arena too full, a plugin's cross-key check); SetupInterrupted
  // when STOP (if given) turns nonzero while the world is built
  Simulation(const Config& config, const WorldParams& params, const Arena& arena,
             const PluginDescriptor& plugin, RunOutput& output,
             const std::atomic<int>* stop = nullptr);
  ~Simulation() override;

  // observers beyond the plugin (snapshots...), called after it, in the order added
  void addObserver(Observer* observer) { observers_.push_back(observer); }
  // from now on CONTROLLER (nullptr: none, the plugin's controllers again) drives every robot
  void setSwarmController(SwarmController* controller) { swarmController_ = controller; }

  void start();
  // one iteration: sense, control, move, consume, world, observe
  void step();
  void finish();
  // from now on each step adds its phases' times to TIMES (nullptr: none, the default); the
  // sense and control apart for a step on one thread only (on more they overlap, and are
  // timed as one, under sense; see setThreadUse for a run's steps on one)
  void setPhaseTimes(PhaseTimes* times) { phaseTimes_ = times; }

  // the control phase alone, robots [BEGIN, END), on this step's readings (step() calls it;
  // public for the micro-benchmarks)
  void control(int begin, int end);

  // the floor of the ground sensors (nullptr: none), before start(); it must outlive the run
  void setGround(const Ground* ground) { world_.setGround(ground); }
  // how many iterations so far began with readings made beside the last observe phase
  int64_t stepsSensedAhead() const { return stepsSensedAhead_; }
  // whether a large swarm on threads senses the next iteration beside the observe phase:
  // Auto when the last step's hooks took an eighth of it or more (the default), Always, or
  // Never. The same results every way; the choice is speed's alone
  enum class SenseAhead { Auto, Always, Never };
  void setSenseAhead(SenseAhead mode) { senseAhead_ = mode; }
  // on more than one thread, whether each step runs on all of them (All) or, by default
  // (Auto), on all of them or on this thread alone, whichever the latest trials found faster
  // (thread_use.h: on a machine whose processors are far apart two threads can be slower than
  // one). The same results every way
  enum class ThreadUse { Auto, All };
  void setThreadUse(ThreadUse mode, ThreadTrials trials = {}) {
    threadUse_ = mode;
    threadChooser_ = ThreadUseChooser(trials);
  }
  // how many iterations so far ran on all the threads (the rest on this thread alone)
  int64_t stepsOnAllThreads() const { return stepsOnAllThreads_; }

  World& world() { return world_; }
  const World& world() const { return world_; }
  Plugin& plugin() { return *plugin_; }

  // WorldView
  const WorldParams& params() const override { return params_; }
  int64_t iteration() const override { return world_.iteration(); }
  int robotCount() const override { return params_.robotCount; }
  const float* x() const override { return world_.robots().x.data(); }
  const float* y() const override { return world_.robots().y.data(); }
  const float* headingDeg() const override { return world_.robots().headingDeg.data(); }
  double* energy() override { return world_.robots().energy.data(); }
  const RobotStatus* status() const override { return world_.robots().status.data(); }
  void neighbors(int robot, float radius, std::vector<int>& out) const override;
  NeighbourLists neighbourLists(float radius) const override;
  int64_t season() const override { return params_.seasonAt(iteration()); }
  int positiveType() const override { return params_.positiveTypeAt(iteration()); }
  double tokenValue(int type) const override { return world_.tokenValueAt(type, iteration()); }
  int activeTokens(int type) const override { return world_.liveTokens(type); }
  RunOutput& output() override { return output_; }
  int tokenCount() const override { return static_cast<int>(world_.tokens().x.size()); }
  const float* tokenX() const override { return world_.tokens().x.data(); }
  const float* tokenY() const override { return world_.tokens().y.data(); }
  const int32_t* tokenType() const override { return world_.tokens().type.data(); }
  const uint8_t* tokenAlive() const override { return world_.tokens().alive.data(); }
  const int32_t* tokenCarrier() const override { return world_.tokens().carrier.data(); }
  const int32_t* robotCarrying() const override { return world_.robots().carrying.data(); }
  bool tokenFits(float x, float y, int ignore) const override {
    return world_.tokenFits(x, y, ignore);
  }
  void placeToken(int token, float x, float y) override;
  void moveToken(int token, float x, float y) override;
  void removeToken(int token, int64_t respawnAfter) override;
  void setTokenValue(int type, double value) override;
  void setRespawnDelay(int type, int64_t delay) override;
  bool robotFits(int robot, float x, float y) const override {
    return robot >= 0 && robot < params_.robotCount && world_.robotFits(robot, x, y);
  }
  void teleportRobot(int robot, float x, float y, float headingDeg) override;
  void setRobotColour(int robot, uint32_t rgb) override;
  const uint32_t* robotColour() const override { return robotColour_.data(); }
  uint32_t groundColourAt(float x, float y) const override {
    return world_.ground() ? world_.ground()->colour(x, y) : 0xFFFFFFu;
  }
  int groundZoneAt(float x, float y) const override {
    return world_.ground() ? world_.ground()->zone(x, y) : -1;
  }
  void stopRun(const std::string& reason) override;
  bool stopRequested() const override { return !stopReason_.empty(); }
  // the reason stopRun gave ("" when none)
  const std::string& stopReason() const { return stopReason_; }

 private:
  // robot ROBOT's context for its controller (here, to be inlined into the control loops)
  RobotContext context(int robot) {
    RobotArrays& r = world_.robots();
    const size_t i = static_cast<size_t>(robot);
    return RobotContext{robot,  world_.iteration(), &r.rng[i], &r.energy[i], &r.status[i], r.x[i],
                        r.y[i], r.headingDeg[i]};
  }
  // robot I's readings: its RAYS hits, and the floor and what it carries when there are any
  RobotSensors sensorsOf(int i, int rays) {
    RobotArrays& r = world_.robots();
    RobotSensors s{&r.hits[static_cast<size_t>(i) * rays], rays, params_.sensorRange};
    if (readsMore_) {
      s.groundColour = r.groundColour[i];
      s.groundZone = r.groundZone[i];
      s.carrying = r.carrying[i];
    }
    return s;
  }
  // ACT clamped into robot I's actuators (NaN, a broken controller, means standing still)
  void limit(int i, const Actuators& act) {
    RobotArrays& r = world_.robots();
    const float vMax = params_.maxTranslation, wMax = params_.maxRotationDeg;
    r.translation[i] =
        act.translation == act.translation ? std::clamp(act.translation, -vMax, vMax) : 0.0f;
    r.rotation[i] = act.rotation == act.rotation ? std::clamp(act.rotation, -wMax, wMax) : 0.0f;
    if (readsMore_) r.grip[i] = act.grip;
  }
  // the control phase of a swarm controller: every robot at once, on this thread
  void controlSwarm();
  // every robot's readings, on the threads: by index, or (sensesInBands) the frames by
  // index and the rays by bands of the world's cell order
  void senseOnThreads();
  bool sensesInBands() const;
  // the next iteration's sense, started on the workers before the observe phase (whose hooks
  // cannot change what it reads but through the edits, which wait for it and spoil it), into
  // the world's spare readings; joinSenseAhead waits for it to be done
  void startSenseAhead();
  void joinSenseAhead();
  // an edit is coming that may change what sensing reads: the sense ahead done and spoilt
  void spoilSenseAhead();
  static constexpr int kSenseAheadChunkRobots = 256;
  // when the phases are timed: the time since SINCE added to PHASE, and SINCE now
  using Clock = std::chrono::steady_clock;
  void mark(PhaseTimes::Phase phase, Clock::time_point& since) {
    if (phaseTimes_ == nullptr) return;
    const Clock::time_point now = Clock::now();
    phaseTimes_->ns[phase] += std::chrono::duration<double, std::nano>(now - since).count();
    since = now;
  }

  // throws WorldEditError unless a hook that may edit the world is running (EDIT names it)
  void checkEditsAllowed(const char* edit) const;
  // hooks that may edit the world run inside this (edits refused elsewhere)
  template <class F>
  void editing(F&& hooks) {
    editsAllowed_ = true;
    try {
      hooks();
    } catch (...) {
      editsAllowed_ = false;
      throw;
    }
    editsAllowed_ = false;
  }

  const WorldParams& params_;
  World world_;
  RunOutput& output_;
  std::unique_ptr<Plugin> plugin_;
  std::vector<std::unique_ptr<Controller>> controllers_;
  // a plugin that controls ranges of robots (Plugin::controlsRanges) gets them as arrays
  bool pluginControlsRanges_ = false;
  std::vector<RobotSensors> rangeSensors_;
  std::vector<Actuators> rangeActuators_;
  std::vector<RobotContext> rangeContexts_;
  std::vector<Observer*> observers_;
  SwarmController* swarmController_ = nullptr;
  std::vector<float> swarmActuators_;  // robots x 2, for the swarm controller
  ThreadPool pool_;
  std::function<void(int)> senseAheadJob_;
  bool sensedAhead_ = false;  // this iteration's readings are made already (in the spare set)
  bool aheadHolds_ = false;   // the next readings are being made, and no edit came since
  int64_t stepsSensedAhead_ = 0;
  SenseAhead senseAhead_ = SenseAhead::Auto;
  ThreadUse threadUse_ = ThreadUse::Auto;
  ThreadUseChooser threadChooser_;
  int64_t stepsOnAllThreads_ = 0;
  double lastHooksNs_ = 0, lastStepNs_ = 0;  // the last banded step's observe hooks, and all of it
  // the plugins' neighbour queries (a const query fills its caches)
  mutable RobotNeighbours neighbours_;
  mutable NeighbourListStore neighbourLists_;
  PhaseTimes* phaseTimes_ = nullptr;
  bool editsAllowed_ = false;
  // a floor or carried tokens: the controllers get the ground and carrying readings and the
  // grips are kept (start() decides; without, the control loop touches neither)
  bool readsMore_ = false;
  std::vector<uint32_t> robotColour_;  // per robot, 0xRRGGBB
  std::string stopReason_;
};

}  // namespace swarmsim
