// simulation.cpp — the step as a short list of named phases.
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>

#include "spatial/robot_proximity.h"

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
  plugin_->onStart(*this);
  for (Observer* o : observers_) o->onStart(*this);
}

void Simulation::control(int begin, int end) {
  RobotArrays& r = world_.robots();
  const int rays = static_cast<int>(params_.rays.size());
  const float vMax = params_.maxTranslation, wMax = params_.maxRotationDeg;
  // the engine enforces the speed limits; NaN (a broken controller) means standing still
  const auto limit = [&](int i, const Actuators& act) {
    r.translation[i] =
        act.translation == act.translation ? std::clamp(act.translation, -vMax, vMax) : 0.0f;
    r.rotation[i] = act.rotation == act.rotation ? std::clamp(act.rotation, -wMax, wMax) : 0.0f;
  };
  if (pluginControlsRanges_) {
    // the range's readings and contexts at once, for the plugin (each range its own part of
    // the arrays: ranges run in parallel)
    for (int i = begin; i < end; ++i) {
      rangeSensors_[i] =
          RobotSensors{&r.hits[static_cast<size_t>(i) * rays], rays, params_.sensorRange};
      rangeActuators_[i] = Actuators{};
      rangeContexts_[i] = context(i);
    }
    plugin_->controlRange(begin, end, rangeSensors_.data() + begin, rangeActuators_.data() + begin,
                          rangeContexts_.data() + begin);
    for (int i = begin; i < end; ++i) limit(i, rangeActuators_[i]);
    return;
  }
  for (int i = begin; i < end; ++i) {
    RobotSensors sensors{&r.hits[static_cast<size_t>(i) * rays], rays, params_.sensorRange};
    Actuators act;
    RobotContext ctx = context(i);
    controllers_[i]->control(sensors, act, ctx);
    limit(i, act);
  }
}

void Simulation::step() {
  const int n = params_.robotCount;
  // (a clock read after each phase when the phases are timed)
  Clock::time_point since = phaseTimes_ != nullptr ? Clock::now() : Clock::time_point{};
  // sense and control: per robot, in parallel (timed apart on one thread)
  if (phaseTimes_ != nullptr && pool_.threads() == 1) {
    world_.sense(0, n);
    mark(PhaseTimes::Sense, since);
    control(0, n);
    mark(PhaseTimes::Control, since);
  } else {
    pool_.parallelFor(n, [this](int b, int e) {
      world_.sense(b, e);
      control(b, e);
    });
    mark(PhaseTimes::Sense, since);
  }
  // move: collisions resolved in rounds, order-independent (the neighbour cells of this
  // iteration, if a controller asked already, now hold old positions)
  world_.move();
  neighbourCellsIteration_ = -1;
  mark(PhaseTimes::Move, since);
  // consume: credit, then tell the controller and the observers
  world_.consume([this](const Consumption& c) {
    RobotContext ctx = context(c.robot);
    controllers_[c.robot]->onConsume(c, ctx);
    plugin_->onConsume(c);
    for (Observer* o : observers_) o->onConsume(c);
  });
  mark(PhaseTimes::Consume, since);
  // world: respawns (seasons follow the iteration number)
  world_.respawn();
  mark(PhaseTimes::Respawn, since);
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
  mark(PhaseTimes::Observe, since);
  if (phaseTimes_ != nullptr) ++phaseTimes_->steps;
}

void Simulation::finish() {
  plugin_->onEnd(*this);
  for (Observer* o : observers_) o->onEnd(*this);
}

void Simulation::rebuildNeighbourCells(float radius) const {
  const auto& r = world_.robots();
  const int robots = params_.robotCount;
  NeighbourCells& cells = neighbourCells_;
  // the cell layout follows the radius (cells at least a body wide)
  if (neighbourCellsRadius_ != radius || cells.start.empty()) {
    const float cell = std::max(radius, params_.robotRadius);
    cells.layout =
        CellLayout(static_cast<float>(params_.width), static_cast<float>(params_.height), cell);
    cells.start.resize(static_cast<size_t>(cells.layout.cells()) + 1);
    cells.binned.resize(static_cast<size_t>(robots));
    cells.cellOf.resize(static_cast<size_t>(robots));
    cells.found.assign(static_cast<size_t>(robots + 63) / 64, 0);
    cells.ids.resize(static_cast<size_t>(robots));
    neighbourCellsRadius_ = radius;
  }
  // count the robots per cell, shifted by one so the prefix sums become the cell starts
  std::fill(cells.start.begin(), cells.start.end(), 0);
  for (int i = 0; i < robots; ++i) {
    const int c = cells.layout.cellY(r.y[i]) * cells.layout.nx + cells.layout.cellX(r.x[i]);
    cells.cellOf[i] = c;
    ++cells.start[c + 1];
  }
  for (size_t c = 1; c < cells.start.size(); ++c) cells.start[c] += cells.start[c - 1];
  // scatter in ascending robot order (each cell's run ascends); start[c] ends at the next
  // cell's start, so shift it back afterwards
  for (int i = 0; i < robots; ++i) {
    cells.binned[cells.start[cells.cellOf[i]]++] = BinnedRobot{r.x[i], r.y[i], i};
  }
  for (size_t c = cells.start.size() - 1; c > 0; --c) cells.start[c] = cells.start[c - 1];
  cells.start[0] = 0;
}

void Simulation::neighbors(int robot, float radius, std::vector<int>& out) const {
  out.clear();
  // a small swarm: every pair tested once per iteration and radius, on the first query after
  // the move (the same distances as robot against robot, so the same sets), each robot's
  // neighbours a row of bits read out in ascending order
  if (params_.robotCount <= kPairwiseRobots) {
    const int words = (params_.robotCount + 63) / 64;
    if (neighbourCellsIteration_ != world_.iteration() || neighbourCellsRadius_ != radius) {
      const auto& robots = world_.robots();
      withinRows_.resize(static_cast<size_t>(params_.robotCount) * static_cast<size_t>(words));
      robotsWithinAll(robots.x.data(), robots.y.data(), params_.robotCount, radius * radius, words,
                      withinRows_.data());
      neighbourCellsIteration_ = world_.iteration();
      neighbourCellsRadius_ = radius;
    }
    forEachRobotIn(withinRows_.data() + static_cast<size_t>(robot) * words, words,
                   [&](int32_t j) { out.push_back(j); });
    return;
  }
  // the cells of this iteration's positions, in cells of the query radius
  if (neighbourCellsIteration_ != world_.iteration() || neighbourCellsRadius_ != radius) {
    rebuildNeighbourCells(radius);
    neighbourCellsIteration_ = world_.iteration();
  }
  // every robot in the rows of cells the square [x-r, x+r] x [y-r, y+r] touches, tested by
  // distance
  NeighbourCells& cells = neighbourCells_;
  const auto& r = world_.robots();
  const float x = r.x[robot], y = r.y[robot], r2 = radius * radius;
  const int x0 = cells.layout.cellX(x - radius), x1 = cells.layout.cellX(x + radius);
  const int y0 = cells.layout.cellY(y - radius), y1 = cells.layout.cellY(y + radius);
  // (each candidate within range sets its bit, without a branch on the distance, which is a
  // coin flip for the predictor; the bits then read out in ascending order, no sort needed)
  uint64_t* found = cells.found.data();
  for (int cy = y0; cy <= y1; ++cy) {
    const BinnedRobot* first = cells.binned.data() + cells.start[cy * cells.layout.nx + x0];
    const BinnedRobot* last = cells.binned.data() + cells.start[cy * cells.layout.nx + x1 + 1];
    for (const BinnedRobot* b = first; b != last; ++b) {
      const float dx = b->x - x, dy = b->y - y;
      const uint64_t kept = (dx * dx + dy * dy <= r2) & (b->robot != robot);
      found[b->robot >> 6] |= kept << (b->robot & 63);
    }
  }
  // every word (one per 64 robots, so a few), cleared for the next query
  const int words = static_cast<int>(cells.found.size());
  int32_t* next = cells.ids.data();
  forEachRobotIn(found, words, [&](int32_t j) { *next++ = j; });
  std::fill(found, found + words, uint64_t{0});
  out.assign(cells.ids.data(), next);
}

}  // namespace swarmsim
