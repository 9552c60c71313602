// wander — a Braitenberg-style obstacle avoider with no evolution.
//
// Each step a robot reads its rays. Every ray that hit a wall or a robot pushes the robot to
// turn away from the hit, the harder the closer it is (closeness = (1 - distance / range)^2, so
// far obstacles barely matter) and the more the ray looks ahead. Tokens are not obstacles: the
// robot drives over them. The robot slows down as the nearest obstacle ahead gets close, and adds a
// small random turn from its own stream so it does not lock into loops (a normal by the
// ziggurat: Marsaglia's polar method, a logarithm and a square root every other step, took
// 3-10% of a wander run). The ray layout is data:
// each ray's direction and side come from env.world.rays, never assumed.
//
// The plugin also counts consumed tokens and writes wander.csv (one row per logging epoch).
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

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace {

using namespace swarmsim;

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

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

// clamp(V, 0, 1) by maxss and minss: GCC otherwise branches on the comparisons, and what a ray
// sees is a coin flip for the branch predictor. The same as std::clamp for V neither NaN nor
// -0 (1 - distance / range is neither)
inline float clampUnit(float v) {
#if defined(__SSE__)
  return _mm_cvtss_f32(_mm_min_ss(_mm_max_ss(_mm_set_ss(v), _mm_setzero_ps()), _mm_set_ss(1.0f)));
#else
  return std::clamp(v, 0.0f, 1.0f);
#endif
}

// a ray of the layout, with its direction precomputed
struct RayGeometry {
  float forward, lateral;  // origin in the robot frame
  float cosAngle, sinAngle;
};

struct WanderSettings {
  float maxTranslation = 0;
  float maxRotationDeg = 0;
  float speedFraction = 0;
  float turnGain = 0;
  float noiseDeg = 0;
  std::vector<RayGeometry> rays;
};

class WanderController : public Controller {
 public:
  WanderController(std::shared_ptr<const WanderSettings> settings, float preferredTurn)
      : settings_(std::move(settings)), preferredTurn_(preferredTurn) {}

  void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) override {
    // each obstacle pushes left or right by its closeness, weighted by how far ahead it is
    float pushRight = 0, pushLeft = 0, ahead = 0;
    const int rays = std::min(sensors.count, static_cast<int>(settings_->rays.size()));
    // (as arithmetic, not branches: what a ray hits is a coin flip for the branch predictor,
    // and GCC turned the selects this loop had into branches, 10-14% of a wander run. A ray
    // that hit no obstacle adds +0, which changes no sum, since none is ever -0)
    for (int k = 0; k < rays; ++k) {
      const RayHit& hit = sensors[k];
      // 1 for a wall or a robot (kinds 1 and 2), else 0 (the integer hidden from the
      // optimiser, which would otherwise branch on it)
      uint32_t isObstacle = static_cast<uint32_t>(hit.kind) - 1u <= 1u;
#if defined(__GNUC__)
      asm("" : "+r"(isObstacle));
#endif
      const float obstacle = static_cast<float>(isObstacle);
      const float nearness = clampUnit(1.0f - hit.distance / sensors.range);
      // (nearness^2 >= 0, so times 0 is +0, as the select gave)
      const float closeness = obstacle * (nearness * nearness);
      const RayGeometry& ray = settings_->rays[k];
      // how far ahead the ray looks: 1 straight ahead, 0.5 sideways, 0 backwards
      const float frontness = 0.5f * (1.0f + ray.cosAngle);
      const float push = closeness * frontness;
      // which side the hit lies on (positive lateral = right of the heading): turn the other way
      const float hitLateral = ray.lateral + hit.distance * ray.sinAngle;
      pushLeft += hitLateral > 0 ? push : 0.0f;
      pushRight += hitLateral < 0 ? push : 0.0f;
      // (rays not looking ahead offer +0, which changes no maximum of values >= 0)
      ahead = std::max(ahead, ray.cosAngle > 0.5f ? closeness : 0.0f);
    }

    // a blocked front turns towards the freer side (or this robot's habit when both are equal)
    const float side = pushRight - pushLeft;
    const float escape = side > 0 ? 1.0f : side < 0 ? -1.0f : preferredTurn_;
    const float turn = std::clamp(side + ahead * escape, -1.0f, 1.0f);

    // slow down near obstacles ahead, turn away, and jitter a little
    const WanderSettings& s = *settings_;
    out.translation = s.maxTranslation * s.speedFraction * (1.0f - ahead);
    const float noise =
        s.noiseDeg > 0 ? static_cast<float>(s.noiseDeg * ctx.rng->zigguratNormal()) : 0;
    out.rotation = std::clamp(s.maxRotationDeg * s.turnGain * turn + noise, -s.maxRotationDeg,
                              s.maxRotationDeg);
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
      settings->rays.push_back({spec.forward, spec.lateral, std::cos(angle), std::sin(angle)});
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
    return std::make_unique<WanderController>(settings_, habit.below(2) == 0 ? -1.0f : 1.0f);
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
  uint64_t seed_;
  std::shared_ptr<const WanderSettings> settings_;
  std::unique_ptr<CsvFile> csv_;
  int64_t positive_ = 0, negative_ = 0;  // this epoch
  int64_t totalPositive_ = 0, totalNegative_ = 0;
  std::vector<int64_t> collected_;  // this epoch, per type
};

}  // namespace

SWARMSIM_PLUGIN(wander, "Braitenberg obstacle avoider: turns away from walls and robots",
                wanderKeys, WanderPlugin)
