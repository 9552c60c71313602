// simulation.cpp — the step as a short list of named phases.
#include "sim/simulation.h"

#include <algorithm>

namespace swarmsim {

Simulation::Simulation(const Config& config, const WorldParams& params, const Arena& arena,
                       const PluginDescriptor& plugin, RunOutput& output)
    : params_(params),
      world_(params, arena, params.seed),
      output_(output),
      plugin_(plugin.create(PluginEnv{config, params, params.seed, output})),
      pool_(params.threads) {
  controllers_.reserve(params.robotCount);
  for (int i = 0; i < params.robotCount; ++i) controllers_.push_back(plugin_->makeController(i));
}

// controllers and the plugin go before the world they point into
Simulation::~Simulation() {
  controllers_.clear();
  plugin_.reset();
}

void Simulation::start() {
  plugin_->onStart(*this);
  for (Observer* o : observers_) o->onStart(*this);
}

RobotContext Simulation::context(int robot) {
  RobotArrays& r = world_.robots();
  RobotContext ctx;
  ctx.robot = robot;
  ctx.iteration = world_.iteration();
  ctx.rng = &r.rng[robot];
  ctx.energy = &r.energy[robot];
  ctx.status = &r.status[robot];
  ctx.x = r.x[robot];
  ctx.y = r.y[robot];
  ctx.headingDeg = r.headingDeg[robot];
  return ctx;
}

void Simulation::control(int begin, int end) {
  RobotArrays& r = world_.robots();
  const int rays = static_cast<int>(params_.rays.size());
  const float vMax = params_.maxTranslation, wMax = params_.maxRotationDeg;
  for (int i = begin; i < end; ++i) {
    RobotSensors sensors{&r.hits[static_cast<size_t>(i) * rays], rays, params_.sensorRange};
    Actuators act;
    RobotContext ctx = context(i);
    controllers_[i]->control(sensors, act, ctx);
    // the engine enforces the speed limits; NaN (a broken controller) means standing still
    r.translation[i] = act.translation == act.translation ? std::clamp(act.translation, -vMax, vMax)
                                                          : 0.0f;
    r.rotation[i] = act.rotation == act.rotation ? std::clamp(act.rotation, -wMax, wMax) : 0.0f;
  }
}

void Simulation::step() {
  const int n = params_.robotCount;
  // sense and control: per robot, in parallel
  pool_.parallelFor(n, [this](int b, int e) {
    world_.sense(b, e);
    control(b, e);
  });
  // move: collisions resolved in rounds, order-independent
  world_.move();
  // consume: credit, then tell the controller and the observers
  world_.consume([this](const Consumption& c) {
    RobotContext ctx = context(c.robot);
    controllers_[c.robot]->onConsume(c, ctx);
    plugin_->onConsume(c);
    for (Observer* o : observers_) o->onConsume(c);
  });
  // world: respawns (seasons follow the iteration number)
  world_.respawn();
  // observe: world-level logic, then per-epoch hooks
  plugin_->onStep(*this);
  for (Observer* o : observers_) o->onStep(*this);
  const int64_t done = world_.iteration() + 1;
  if (done % params_.logEpoch == 0) {
    const int64_t epoch = done / params_.logEpoch;
    plugin_->onEpoch(*this, epoch);
    for (Observer* o : observers_) o->onEpoch(*this, epoch);
  }
  world_.advance();
}

void Simulation::finish() {
  plugin_->onEnd(*this);
  for (Observer* o : observers_) o->onEnd(*this);
}

void Simulation::neighbors(int robot, float radius, std::vector<int>& out) const {
  out.clear();
  const auto& r = world_.robots();
  // the grid of this iteration's positions, in cells of the query radius
  if (neighbourGridIteration_ != world_.iteration() || neighbourGridRadius_ != radius) {
    if (neighbourGridRadius_ != radius) {
      neighbourGrid_.reset(static_cast<float>(params_.width),
                           static_cast<float>(params_.height),
                           std::max(radius, params_.robotRadius));
    }
    neighbourGrid_.rebuild(r.x.data(), r.y.data(), params_.robotCount);
    neighbourGridIteration_ = world_.iteration();
    neighbourGridRadius_ = radius;
  }
  const float x = r.x[robot], y = r.y[robot], r2 = radius * radius;
  neighbourGrid_.forEachCandidate(x, y, radius, [&](int32_t j) {
    if (j == robot) return;
    const float dx = r.x[j] - x, dy = r.y[j] - y;
    if (dx * dx + dy * dy <= r2) out.push_back(j);
  });
  std::sort(out.begin(), out.end());
}

}  // namespace swarmsim
