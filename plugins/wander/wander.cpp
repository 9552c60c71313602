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

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__SSE__)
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

// std::clamp(V, LO, HI) by maxss and minss: GCC otherwise branches on the comparisons, and
// what a ray sees, or which side is freer, is a coin flip for the branch predictor. The same
// result for V not NaN, except -0 against LO = +0 (maxss gives LO; 1 - distance / range is
// never -0)
inline float clampBySelects(float v, float lo, float hi) {
#if defined(__SSE__)
  return _mm_cvtss_f32(_mm_min_ss(_mm_max_ss(_mm_set_ss(v), _mm_set_ss(lo)), _mm_set_ss(hi)));
#else
  return std::clamp(v, lo, hi);
#endif
}

// SIDE > 0 ? 1 : SIDE < 0 ? -1 : OTHERWISE, by bit selects
inline float escapeTurn(float side, float otherwise) {
#if defined(__SSE__)
  const __m128 v = _mm_set_ss(side), zero = _mm_setzero_ps();
  const __m128 right = _mm_cmpgt_ss(v, zero), left = _mm_cmplt_ss(v, zero);
  const __m128 neither = _mm_andnot_ps(_mm_or_ps(right, left), _mm_set_ss(otherwise));
  return _mm_cvtss_f32(
      _mm_or_ps(_mm_or_ps(_mm_and_ps(right, _mm_set_ss(1.0f)), _mm_and_ps(left, _mm_set_ss(-1.0f))),
                neither));
#else
  return side > 0 ? 1.0f : side < 0 ? -1.0f : otherwise;
#endif
}

// a ray of the layout, with its direction precomputed
struct RayGeometry {
  float forward, lateral;  // origin in the robot frame
  float cosAngle, sinAngle;
  float frontness;  // how far ahead the ray looks: 0.5 (1 + cos), 1 straight ahead, 0 backwards
};

#if defined(__SSE2__)
// a ray's constants as vectors of four, for fourWanderSteps: lateral origin, sine, frontness,
// and whether it looks ahead (cos > 0.5: all bits set)
struct RayVectors {
  __m128 lateral, sinAngle, frontness, looksAhead;
};
#endif

struct WanderSettings {
  float maxTranslation = 0;
  float maxRotationDeg = 0;
  float speedFraction = 0;
  float turnGain = 0;
  float noiseDeg = 0;
  std::vector<RayGeometry> rays;
#if defined(__SSE2__)
  std::vector<RayVectors> rayVectors;  // the same rays
#endif
};

// the plain rule for one robot with habit PREFERREDTURN (its side when both push alike)
void wanderStep(const WanderSettings& s, float preferredTurn, const RobotSensors& sensors,
                Actuators& out, RobotContext& ctx) {
  // each obstacle pushes left or right by its closeness, weighted by how far ahead it is
  // (as arithmetic, not branches: what a ray hits is a coin flip for the branch predictor,
  // and GCC turned the selects this loop had into branches, 10-14% of a wander run. A ray
  // that hit no obstacle adds +0, which changes no sum, since none is ever -0)
  float pushRight = 0, pushLeft = 0, ahead = 0;
  const int rays = std::min(sensors.count, static_cast<int>(s.rays.size()));
  for (int k = 0; k < rays; ++k) {
    const RayHit& hit = sensors[k];
    // 1 for a wall or a robot (kinds 1 and 2), else 0 (the integer hidden from the
    // optimiser, which would otherwise branch on it)
    uint32_t isObstacle = static_cast<uint32_t>(hit.kind) - 1u <= 1u;
#if defined(__GNUC__)
    asm("" : "+r"(isObstacle));
#endif
    const float obstacle = static_cast<float>(isObstacle);
    const float nearness = clampBySelects(1.0f - hit.distance / sensors.range, 0.0f, 1.0f);
    // (nearness^2 >= 0, so times 0 is +0, as the select gave)
    const float closeness = obstacle * (nearness * nearness);
    const RayGeometry& ray = s.rays[k];
    const float push = closeness * ray.frontness;
    // which side the hit lies on (positive lateral = right of the heading): turn the other way
    const float hitLateral = ray.lateral + hit.distance * ray.sinAngle;
    pushLeft += hitLateral > 0 ? push : 0.0f;
    pushRight += hitLateral < 0 ? push : 0.0f;
    // (rays not looking ahead offer +0, which changes no maximum of values >= 0)
    ahead = std::max(ahead, ray.cosAngle > 0.5f ? closeness : 0.0f);
  }

  // a blocked front turns towards the freer side (or this robot's habit when both are equal;
  // the choice and the clamps by selects, as which side is freer is a coin flip too)
  const float side = pushRight - pushLeft;
  const float escape = escapeTurn(side, preferredTurn);
  const float turn = clampBySelects(side + ahead * escape, -1.0f, 1.0f);

  // slow down near obstacles ahead, turn away, and jitter a little
  out.translation = s.maxTranslation * s.speedFraction * (1.0f - ahead);
  const float noise =
      s.noiseDeg > 0 ? static_cast<float>(s.noiseDeg * ctx.rng->zigguratNormal()) : 0;
  out.rotation = clampBySelects(s.maxRotationDeg * s.turnGain * turn + noise, -s.maxRotationDeg,
                                s.maxRotationDeg);
}

#if defined(__SSE2__)
// the plain rule for four robots at once, robot j in lane j: per ray the same operations in
// the same order as wanderStep's, so each lane ends with the bits robot j's own step gives.
// Their readings must have the same count and range (the engine's always do)
void fourWanderSteps(const WanderSettings& s, const float* preferredTurn,
                     const RobotSensors* sensors, Actuators* out, RobotContext* ctx) {
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128 range = _mm_set1_ps(sensors[0].range);
  const __m128i wall = _mm_set1_epi32(static_cast<int>(HitKind::Wall));
  const __m128i robot = _mm_set1_epi32(static_cast<int>(HitKind::Robot));
  const __m128i kindByte = _mm_set1_epi32(0xFF);
  __m128 pushRight = zero, pushLeft = zero, ahead = zero;
  const int rays = std::min(sensors[0].count, static_cast<int>(s.rays.size()));
  for (int k = 0; k < rays; ++k) {
    // ray k of the four robots: the distances, and the words holding the kinds (their
    // padding bytes masked off)
    const __m128 h0 = _mm_loadu_ps(reinterpret_cast<const float*>(&sensors[0][k]));
    const __m128 h1 = _mm_loadu_ps(reinterpret_cast<const float*>(&sensors[1][k]));
    const __m128 h2 = _mm_loadu_ps(reinterpret_cast<const float*>(&sensors[2][k]));
    const __m128 h3 = _mm_loadu_ps(reinterpret_cast<const float*>(&sensors[3][k]));
    const __m128 low01 = _mm_unpacklo_ps(h0, h1), low23 = _mm_unpacklo_ps(h2, h3);
    const __m128 distance = _mm_movelh_ps(low01, low23);
    const __m128i kind = _mm_and_si128(_mm_castps_si128(_mm_movehl_ps(low23, low01)), kindByte);
    const __m128 obstacle =
        _mm_castsi128_ps(_mm_or_si128(_mm_cmpeq_epi32(kind, wall), _mm_cmpeq_epi32(kind, robot)));
    // closeness: clamp(1 - distance / range, 0, 1)^2 for an obstacle, else +0
    const __m128 nearness =
        _mm_min_ps(_mm_max_ps(_mm_sub_ps(one, _mm_div_ps(distance, range)), zero), one);
    const __m128 closeness = _mm_and_ps(obstacle, _mm_mul_ps(nearness, nearness));
    const RayVectors& ray = s.rayVectors[static_cast<size_t>(k)];
    const __m128 push = _mm_mul_ps(closeness, ray.frontness);
    const __m128 hitLateral = _mm_add_ps(ray.lateral, _mm_mul_ps(distance, ray.sinAngle));
    pushLeft = _mm_add_ps(pushLeft, _mm_and_ps(_mm_cmpgt_ps(hitLateral, zero), push));
    pushRight = _mm_add_ps(pushRight, _mm_and_ps(_mm_cmplt_ps(hitLateral, zero), push));
    // (a ray not looking ahead offers +0, which leaves the maximum as it is)
    ahead = _mm_max_ps(ahead, _mm_and_ps(ray.looksAhead, closeness));
  }

  // the escape, the turn and the speeds, as wanderStep's selects
  const __m128 side = _mm_sub_ps(pushRight, pushLeft);
  const __m128 right = _mm_cmpgt_ps(side, zero), left = _mm_cmplt_ps(side, zero);
  const __m128 escape =
      _mm_or_ps(_mm_or_ps(_mm_and_ps(right, one), _mm_and_ps(left, _mm_set1_ps(-1.0f))),
                _mm_andnot_ps(_mm_or_ps(right, left), _mm_loadu_ps(preferredTurn)));
  const __m128 turn = _mm_min_ps(
      _mm_max_ps(_mm_add_ps(side, _mm_mul_ps(ahead, escape)), _mm_set1_ps(-1.0f)), one);
  alignas(16) float translation[4], rotation[4], noise[4] = {0, 0, 0, 0};
  _mm_store_ps(translation,
               _mm_mul_ps(_mm_set1_ps(s.maxTranslation * s.speedFraction), _mm_sub_ps(one, ahead)));
  if (s.noiseDeg > 0) {
    for (int j = 0; j < 4; ++j)
      noise[j] = static_cast<float>(s.noiseDeg * ctx[j].rng->zigguratNormal());
  }
  const __m128 limit = _mm_set1_ps(s.maxRotationDeg);
  _mm_store_ps(rotation,
               _mm_min_ps(_mm_max_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(s.maxRotationDeg * s.turnGain),
                                                           turn),
                                                _mm_load_ps(noise)),
                                     _mm_sub_ps(zero, limit)),
                          limit));
  for (int j = 0; j < 4; ++j) out[j] = Actuators{translation[j], rotation[j]};
}
#endif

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
#if defined(__SSE2__)
      const RayGeometry& ray = settings->rays.back();
      settings->rayVectors.push_back(
          {_mm_set1_ps(ray.lateral), _mm_set1_ps(ray.sinAngle), _mm_set1_ps(ray.frontness),
           _mm_castsi128_ps(_mm_set1_epi32(ray.cosAngle > 0.5f ? -1 : 0))});
#endif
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

  // the control phase four robots at a time (their readings side by side in vectors): a
  // wander run's controllers took 30 ns a robot-step one by one
  bool controlsRanges() const override { return true; }
  void controlRange(int begin, int end, const RobotSensors* sensors, Actuators* out,
                    RobotContext* ctx) override {
    const WanderSettings& s = *settings_;
    const int n = end - begin;
    int j = 0;
#if defined(__SSE2__)
    for (; j + 4 <= n; j += 4) {
      const RobotSensors* four = sensors + j;
      const bool alike = four[1].count == four[0].count && four[2].count == four[0].count &&
                         four[3].count == four[0].count && four[1].range == four[0].range &&
                         four[2].range == four[0].range && four[3].range == four[0].range;
      if (!alike) break;
      fourWanderSteps(s, &preferredTurn_[static_cast<size_t>(begin + j)], four, out + j, ctx + j);
    }
#endif
    for (; j < n; ++j) {
      wanderStep(s, preferredTurn_[static_cast<size_t>(begin + j)], sensors[j], out[j], ctx[j]);
    }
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
  std::vector<float> preferredTurn_;  // per robot, its controller's habit
  std::unique_ptr<CsvFile> csv_;
  int64_t positive_ = 0, negative_ = 0;  // this epoch
  int64_t totalPositive_ = 0, totalNegative_ = 0;
  std::vector<int64_t> collected_;  // this epoch, per type
};

}  // namespace

SWARMSIM_PLUGIN(wander, "Braitenberg obstacle avoider: turns away from walls and robots",
                wanderKeys, WanderPlugin)
