// seeker — a tiny token seeker, the example controller of the template project.
//
// Unlike wander, which ignores tokens, a seeker steers towards the nearest token any of its rays
// sees. It turns away from a wall or robot close ahead, and when it sees nothing it drives a
// slow curve so that it sweeps the arena. The ray layout comes from the configuration.
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "swarmsim/plugin.h"

namespace {

using namespace swarmsim;

// every key the plugin reads, with its default and doc
std::vector<KeyDecl> seekerKeys() {
  return {
      realKey("gSeekerCruiseTurnDeg", 3.0, -180, 180,
              "turn per iteration when no token is in sight, degrees (the sweep curve)"),
      realKey("gSeekerAvoidDistance", 40.0, 0, 10000,
              "a wall or robot closer than this (px) ahead makes the seeker turn away"),
  };
}

// a ray's hit point in the robot frame: x ahead, y to the right
struct HitPoint {
  float ahead, right;
};

HitPoint hitPoint(const RaySpec& ray, float distance) {
  const float angle = ray.angleDeg * std::numbers::pi_v<float> / 180.0f;
  return {ray.forward + distance * std::cos(angle), ray.lateral + distance * std::sin(angle)};
}

class SeekerController : public Controller {
 public:
  SeekerController(std::vector<RaySpec> rays, float maxSpeed, float maxTurnDeg, float cruiseDeg,
                   float avoidDistance)
      : rays_(std::move(rays)),
        maxSpeed_(maxSpeed),
        maxTurnDeg_(maxTurnDeg),
        cruiseDeg_(cruiseDeg),
        avoidDistance_(avoidDistance) {}

  void control(const RobotSensors& sensors, Actuators& out, RobotContext& /*ctx*/) override {
    // the nearest token in sight, and whether an obstacle is close ahead
    float nearestToken = sensors.range + 1;
    float tokenBearingDeg = 0;
    bool blocked = false;
    for (int k = 0; k < sensors.count && k < static_cast<int>(rays_.size()); ++k) {
      const RayHit& hit = sensors[k];
      const HitPoint p = hitPoint(rays_[k], hit.distance);
      if (hit.kind == HitKind::Token && hit.distance < nearestToken) {
        nearestToken = hit.distance;
        tokenBearingDeg = std::atan2(p.right, p.ahead) * 180.0f / std::numbers::pi_v<float>;
      } else if ((hit.kind == HitKind::Wall || hit.kind == HitKind::Robot) &&
                 hit.distance < avoidDistance_ && p.ahead > 0) {
        blocked = true;
      }
    }

    // avoid first, then seek, else sweep
    out.translation = maxSpeed_;
    if (blocked) {
      out.translation = 0;
      out.rotation = maxTurnDeg_;
    } else if (nearestToken <= sensors.range) {
      out.rotation = tokenBearingDeg;  // the engine clamps to the maximum turn
    } else {
      out.rotation = cruiseDeg_;
    }
  }

 private:
  std::vector<RaySpec> rays_;
  float maxSpeed_, maxTurnDeg_, cruiseDeg_, avoidDistance_;
};

class SeekerPlugin : public Plugin {
 public:
  explicit SeekerPlugin(const PluginEnv& env)
      : rays_(env.world.rays),
        maxSpeed_(env.world.maxTranslation),
        maxTurnDeg_(env.world.maxRotationDeg),
        cruiseDeg_(static_cast<float>(env.config.getReal("gSeekerCruiseTurnDeg"))),
        avoidDistance_(static_cast<float>(env.config.getReal("gSeekerAvoidDistance"))) {}

  std::unique_ptr<Controller> makeController(int /*robot*/) override {
    return std::make_unique<SeekerController>(rays_, maxSpeed_, maxTurnDeg_, cruiseDeg_,
                                              avoidDistance_);
  }

  // a world-level result in run.json: tokens collected over the whole run
  void onConsume(const Consumption& /*event*/) override { ++collected_; }
  void onEnd(WorldView& world) override {
    world.output().setResult("seekerTokensCollected", static_cast<double>(collected_));
  }

 private:
  std::vector<RaySpec> rays_;
  float maxSpeed_, maxTurnDeg_, cruiseDeg_, avoidDistance_;
  long collected_ = 0;
};

}  // namespace

SWARMSIM_PLUGIN(seeker, "template example: steers towards the nearest token in sight", seekerKeys,
                SeekerPlugin)
