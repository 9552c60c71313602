// wander — a Braitenberg-style obstacle avoider with no evolution: the example plugin.
//
// Each step a robot reads its rays. Every ray that hit a wall or a robot pushes the robot to
// turn away from the hit, the harder the closer it is (closeness = (1 - distance / range)^2, so
// far obstacles barely matter) and the more the ray looks ahead. Tokens are not obstacles: the
// robot drives over them. The robot slows down as the nearest obstacle ahead gets close, and
// adds a small random turn from its own stream so it does not lock into loops. The ray layout
// is data: each ray's direction and side come from env.world.rays, never assumed.
//
// The plugin also counts consumed tokens and writes wander.csv (one row per logging epoch).
//
// What a plugin is: keys (wanderKeys), a Plugin made once per run (WanderPlugin), and one
// Controller per robot (WanderController) whose control() turns readings into actuators; the
// SWARMSIM_PLUGIN line at the end exports them. prj/template is the copy to start from.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/plugin.h"
#include "wander.h"

namespace swarmsim::wander {

// the keys the plugin reads (the engine validates them, --print-config lists them)
std::vector<KeyDecl> wanderKeys() {
  return {
      realKey("gWanderSpeed", 1.0, 0, 1,
              "cruising speed as a fraction of gMaxTranslationalSpeed (obstacles slow it down)"),
      realKey("gWanderTurnGain", 1.0, 0, 10,
              "turn rate, as a fraction of gMaxRotationalSpeed, for an obstacle touching the "
              "robot straight ahead"),
      realKey("gWanderNoiseDeg", 2.0, 0, 180,
              "standard deviation of the random turn added every step, degrees"),
      boolKey("gWanderCsv", true, "write wander.csv: tokens collected per logging epoch"),
  };
}

void wanderStep(const WanderSettings& s, float preferredTurn, const RobotSensors& sensors,
                Actuators& out, RobotContext& ctx) {
  // each obstacle pushes left or right by its closeness, weighted by how far ahead it looks
  float pushRight = 0, pushLeft = 0, ahead = 0;
  const int rays = std::min(sensors.count, static_cast<int>(s.rays.size()));
  for (int k = 0; k < rays; ++k) {
    const RayHit& hit = sensors[k];
    if (hit.kind != HitKind::Wall && hit.kind != HitKind::Robot) continue;
    const float nearness = std::clamp(1.0f - hit.distance / sensors.range, 0.0f, 1.0f);
    const float closeness = nearness * nearness;
    const RayGeometry& ray = s.rays[static_cast<size_t>(k)];
    const float push = closeness * ray.frontness;
    // which side the hit lies on (positive lateral = right of the heading): turn the other way
    const float hitLateral = ray.lateral + hit.distance * ray.sinAngle;
    if (hitLateral > 0) pushLeft += push;
    if (hitLateral < 0) pushRight += push;
    // the nearest obstacle in the front cone sets the speed
    if (ray.cosAngle > 0.5f) ahead = std::max(ahead, closeness);
  }

  // a blocked front turns towards the freer side (or this robot's habit when both are equal)
  const float side = pushRight - pushLeft;
  const float escape = side > 0 ? 1.0f : side < 0 ? -1.0f : preferredTurn;
  const float turn = std::clamp(side + ahead * escape, -1.0f, 1.0f);

  // slow down near obstacles ahead, turn away, and jitter a little (the robot's own stream)
  out.translation = s.maxTranslation * s.speedFraction * (1.0f - ahead);
  const float noise =
      s.noiseDeg > 0 ? static_cast<float>(s.noiseDeg * ctx.rng->zigguratNormal()) : 0;
  out.rotation = std::clamp(s.maxRotationDeg * s.turnGain * turn + noise, -s.maxRotationDeg,
                            s.maxRotationDeg);
}

namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

// one robot's controller: the shared settings and its own habit
class WanderController : public Controller {
 public:
  WanderController(std::shared_ptr<const WanderSettings> settings, float preferredTurn)
      : settings_(std::move(settings)), preferredTurn_(preferredTurn) {}

  void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) override {
    wanderStep(*settings_, preferredTurn_, sensors, out, ctx);
  }

 private:
  std::shared_ptr<const WanderSettings> settings_;
  float preferredTurn_;
};

class WanderPlugin : public Plugin {
 public:
  explicit WanderPlugin(const PluginEnv& env)
      : seed_(env.seed), collected_(static_cast<size_t>(env.world.tokenTypes), 0) {
    // settings shared by every controller
    auto settings = std::make_shared<WanderSettings>();
    settings->maxTranslation = env.world.maxTranslation;
    settings->maxRotationDeg = env.world.maxRotationDeg;
    settings->speedFraction = static_cast<float>(env.config.getReal("gWanderSpeed"));
    settings->turnGain = static_cast<float>(env.config.getReal("gWanderTurnGain"));
    settings->noiseDeg = static_cast<float>(env.config.getReal("gWanderNoiseDeg"));
    for (const RaySpec& spec : env.world.rays) {
      const float angle = spec.angleDeg * kDegToRad;
      const float cosAngle = std::cos(angle);
      settings->rays.push_back(
          {spec.forward, spec.lateral, cosAngle, std::sin(angle), 0.5f * (1.0f + cosAngle)});
    }
    settings_ = std::move(settings);

    // the per-epoch log: epoch, iteration, positive and negative tokens, then each type
    if (env.config.getBool("gWanderCsv")) {
      std::vector<std::string> header{"epoch", "iteration", "positive", "negative"};
      for (int type = 0; type < env.world.tokenTypes; ++type)
        header.push_back("type" + std::to_string(type));
      csv_ = std::make_unique<CsvFile>(env.output.dir() / "wander.csv", std::move(header));
    }
  }

  std::unique_ptr<Controller> makeController(int robot) override {
    // a fixed left or right habit per robot, from the plugin's own stream
    Rng habit = Rng::stream(seed_, StreamKind::PluginWorld, static_cast<uint64_t>(robot));
    const float preferredTurn = habit.below(2) == 0 ? -1.0f : 1.0f;
    if (static_cast<size_t>(robot) >= preferredTurn_.size())
      preferredTurn_.resize(static_cast<size_t>(robot) + 1, 0.0f);
    preferredTurn_[static_cast<size_t>(robot)] = preferredTurn;
    return std::make_unique<WanderController>(settings_, preferredTurn);
  }

  // (optional, for speed: the engine hands a plugin that asks for it a range of robots at
  // once; wander_fast.cpp steps four robots per vector, to the bit what control() gives)
  bool controlsRanges() const override { return true; }
  void controlRange(int begin, int end, const RobotSensors* sensors, Actuators* out,
                    RobotContext* ctx) override {
    const float* habits = preferredTurn_.data() + begin;
    const int n = end - begin;
    int j = 0;
    for (; j + 4 <= n && sameShape(sensors + j); j += 4) {
      fourWanderSteps(*settings_, habits + j, sensors + j, out + j, ctx + j);
    }
    for (; j < n; ++j) wanderStep(*settings_, habits[j], sensors[j], out[j], ctx[j]);
  }

  void onConsume(const Consumption& event) override {
    if (event.value > 0) {
      ++positive_;
      ++totalPositive_;
    } else {
      ++negative_;
      ++totalNegative_;
    }
    if (event.tokenType >= 0 && static_cast<size_t>(event.tokenType) < collected_.size())
      ++collected_[event.tokenType];
  }

  void onEpoch(WorldView& world, int64_t epoch) override {
    if (csv_) {
      std::vector<std::string> row{std::to_string(epoch), std::to_string(world.iteration()),
                                   std::to_string(positive_), std::to_string(negative_)};
      for (int64_t count : collected_) row.push_back(std::to_string(count));
      csv_->addRow(row);
      csv_->flush();
    }
    positive_ = negative_ = 0;
    std::fill(collected_.begin(), collected_.end(), 0);
  }

  void onEnd(WorldView& world) override {
    // totals for run.json; the ratio is undefined when nothing was collected
    const int64_t total = totalPositive_ + totalNegative_;
    world.output().setResult("wanderTokensCollected", static_cast<double>(total));
    world.output().setResult("wanderPositiveRatio",
                             total > 0 ? std::optional<double>(static_cast<double>(totalPositive_) /
                                                               static_cast<double>(total))
                                       : std::nullopt);
    if (csv_) csv_->flush();
  }

 private:
  // whether four robots' readings have the same count and range (the engine's always do)
  static bool sameShape(const RobotSensors* four) {
    for (int j = 1; j < 4; ++j) {
      if (four[j].count != four[0].count || four[j].range != four[0].range) return false;
    }
    return true;
  }

  uint64_t seed_;
  std::shared_ptr<const WanderSettings> settings_;
  std::vector<float> preferredTurn_;  // per robot, its controller's habit
  std::unique_ptr<CsvFile> csv_;
  int64_t positive_ = 0, negative_ = 0;  // this epoch
  int64_t totalPositive_ = 0, totalNegative_ = 0;
  std::vector<int64_t> collected_;  // this epoch, per type
};

}  // namespace
}  // namespace swarmsim::wander

SWARMSIM_PLUGIN(wander, "Braitenberg obstacle avoider: turns away from walls and robots",
                swarmsim::wander::wanderKeys, swarmsim::wander::WanderPlugin)
