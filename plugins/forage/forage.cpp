// forage — central-place foraging: robots carry tokens from anywhere to a nest drawn on the
// floor, the second example plugin, and the one that shows the world-level API (plugin.h).
//
// The world: a floor image (gGroundImageFilename) whose palette (gGroundPalette) names the nest
// as a zone (gForageNestZone); token type 0 is carried (gCarriedTokenTypes = 0), not consumed.
//
// A robot's controller (ForageController), by hand, from its own readings only:
//   - a wall or robot close ahead: turn away (its rays);
//   - holding nothing: ask to pick up (Grip::PickUp, which takes a token the body touches),
//     steer to the nearest token a ray sees, else sweep a curve with a little noise;
//   - holding a token: steer to the nest's centre (worked out once by the plugin from the
//     floor image), and once the ground sensor has read the nest zone for gForageDropDepth
//     steps in a row (well inside it), drop the token (Grip::Drop) and turn back out.
// The plugin, at the world level (onStep, one thread):
//   - a token a robot dropped in the nest is delivered: counted and removed, back on the
//     floor at a random free place after gTokenRespawnDelay (removeToken);
//   - robots that carry are drawn orange, the others in the default blue (setRobotColour);
//   - with gForageStopAfter > 0 the run stops once that many were delivered (stopRun);
//   - forage.csv: tokens delivered per logging epoch; run.json: the totals.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/plugin.h"

namespace swarmsim::forage {

namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;
constexpr uint32_t kCarryingColour = 0xE07000;  // orange

std::vector<KeyDecl> forageKeys() {
  return {
      intKey("gForageNestZone", 1, 0, 255, "the zone of gGroundPalette that is the nest"),
      intKey("gForageDropDepth", 12, 1, 10000,
             "steps a carrying robot drives on inside the nest before it drops its token"),
      intKey("gForageStopAfter", 0, 0, 1000000000,
             "stop the run once this many tokens were delivered (0: run every iteration)"),
      realKey("gForageAvoidDistance", 30, 0, 10000,
              "a wall or robot closer than this (px) ahead makes a robot turn away"),
      realKey("gForageCruiseTurnDeg", 10, 0, 180,
              "a searching robot that sees no token turns a random angle in +-this per "
              "iteration, degrees (a zero-mean walk: searchers spread out)"),
      boolKey("gForageCsv", true, "write forage.csv: tokens delivered per logging epoch"),
  };
}

// what every controller shares; the nest's centre is filled in by the plugin's onStart
struct Settings {
  std::vector<RaySpec> rays;
  float maxSpeed = 0, maxTurnDeg = 0, avoidDistance = 0, cruiseDeg = 0;
  int nestZone = 1, dropDepth = 12;
  float nestX = 0, nestY = 0;
};

// the signed turn (degrees, in (-180, 180]) from HEADINGDEG towards BEARINGDEG
float turnTowards(float headingDeg, float bearingDeg) {
  float d = std::fmod(bearingDeg - headingDeg, 360.0f);
  if (d > 180.0f) d -= 360.0f;
  if (d <= -180.0f) d += 360.0f;
  return d;
}

class ForageController : public Controller {
 public:
  explicit ForageController(std::shared_ptr<const Settings> s) : s_(std::move(s)) {}

  void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) override {
    const Settings& s = *s_;
    // what the rays see: the nearest token's bearing, an obstacle close ahead and on which side
    float nearest = sensors.range + 1, tokenBearing = 0;
    bool blocked = false;
    float obstacleSide = 0;
    const int rays = std::min(sensors.count, static_cast<int>(s.rays.size()));
    for (int k = 0; k < rays; ++k) {
      const RayHit& hit = sensors[k];
      const RaySpec& ray = s.rays[static_cast<size_t>(k)];
      const float a = ray.angleDeg * kDegToRad;
      const float ahead = ray.forward + hit.distance * std::cos(a);
      const float right = ray.lateral + hit.distance * std::sin(a);
      if (hit.kind == HitKind::Token && hit.distance < nearest) {
        nearest = hit.distance;
        tokenBearing = std::atan2(right, ahead) / kDegToRad;
      } else if ((hit.kind == HitKind::Wall || hit.kind == HitKind::Robot) &&
                 hit.distance < s.avoidDistance && ahead > 0) {
        blocked = true;
        obstacleSide += right;
      }
    }
    const bool inNest = sensors.groundZone == s.nestZone;
    stepsInNest_ = inNest ? stepsInNest_ + 1 : 0;
    out.translation = s.maxSpeed;
    if (blocked && avoiding_ == 0) {
      // a new obstacle: turn away from its side (a coin flip when straight ahead) and keep at
      // it for a while, so that homing does not turn the robot straight back into it
      avoiding_ = kAvoidSteps;
      avoidTurn_ = obstacleSide > 0 ? -1.0f : obstacleSide < 0 ? 1.0f
                   : ctx.rng->below(2) == 0 ? -1.0f : 1.0f;
    }
    if (avoiding_ > 0) {
      // turn on the spot while blocked, then drive straight on
      --avoiding_;
      if (sensors.carrying < 0) out.grip = Grip::PickUp;
      out.translation = blocked ? 0.0f : s.maxSpeed;
      out.rotation = blocked ? avoidTurn_ * s.maxTurnDeg : 0.0f;
    } else if (sensors.carrying >= 0) {
      // home to the nest; deep enough inside, drop and leave
      const float bearing = std::atan2(s.nestY - ctx.y, s.nestX - ctx.x) / kDegToRad;
      out.rotation = turnTowards(ctx.headingDeg, bearing);
      if (stepsInNest_ >= s.dropDepth) out.grip = Grip::Drop;
    } else if (inNest) {
      // empty-handed in the nest: head out, away from its centre
      const float bearing = std::atan2(ctx.y - s.nestY, ctx.x - s.nestX) / kDegToRad;
      out.rotation = turnTowards(ctx.headingDeg, bearing);
    } else {
      out.grip = Grip::PickUp;
      out.rotation = nearest <= sensors.range
                         ? tokenBearing
                         : static_cast<float>(ctx.rng->uniform(-s.cruiseDeg, s.cruiseDeg));
    }
  }

 private:
  static constexpr int kAvoidSteps = 25;  // steps an avoidance lasts once begun
  std::shared_ptr<const Settings> s_;
  int stepsInNest_ = 0;  // how many steps in a row the ground sensor read the nest
  int avoiding_ = 0;     // steps left of the current avoidance
  float avoidTurn_ = 1;  // its direction: -1 left, 1 right
};

class ForagePlugin : public Plugin {
 public:
  explicit ForagePlugin(const PluginEnv& env) : settings_(std::make_shared<Settings>()) {
    Settings& s = *settings_;
    s.rays = env.world.rays;
    s.maxSpeed = env.world.maxTranslation;
    s.maxTurnDeg = env.world.maxRotationDeg;
    s.avoidDistance = static_cast<float>(env.config.getReal("gForageAvoidDistance"));
    s.cruiseDeg = static_cast<float>(env.config.getReal("gForageCruiseTurnDeg"));
    s.nestZone = static_cast<int>(env.config.getInt("gForageNestZone"));
    s.dropDepth = static_cast<int>(env.config.getInt("gForageDropDepth"));
    stopAfter_ = env.config.getInt("gForageStopAfter");
    respawnDelay_ = env.world.respawnDelay;
    // the world forage needs: a nest zone on a floor, and type 0 carried
    const std::string where = env.config.where("gForageNestZone").str();
    const bool named = std::any_of(env.world.groundPalette.begin(), env.world.groundPalette.end(),
                                   [&](const GroundZone& z) { return z.zone == s.nestZone; });
    if (!named) {
      throw ConfigError(where + ": key 'gForageNestZone': zone " + std::to_string(s.nestZone) +
                        " is not in gGroundPalette (set at " +
                        env.config.where("gGroundPalette").str() +
                        "): forage needs a floor image with a nest zone");
    }
    if (!env.world.carryableType(0)) {
      throw ConfigError(env.config.where("gCarriedTokenTypes").str() +
                        ": key 'gCarriedTokenTypes': forage needs token type 0 carried; set "
                        "gCarriedTokenTypes = 0");
    }
    if (env.config.getBool("gForageCsv")) {
      csv_ = std::make_unique<CsvFile>(
          env.output.dir() / "forage.csv",
          std::vector<std::string>{"epoch", "iteration", "delivered", "total", "carried"});
    }
  }

  std::unique_ptr<Controller> makeController(int /*robot*/) override {
    return std::make_unique<ForageController>(settings_);
  }

  void onStart(WorldView& world) override {
    // the nest's centre: the mean of its pixels' centres
    double sx = 0, sy = 0, count = 0;
    const WorldParams& p = world.params();
    for (int y = 0; y < p.height; ++y) {
      for (int x = 0; x < p.width; ++x) {
        const float cx = static_cast<float>(x) + 0.5f, cy = static_cast<float>(y) + 0.5f;
        if (world.groundZoneAt(cx, cy) != settings_->nestZone) continue;
        sx += cx;
        sy += cy;
        ++count;
      }
    }
    if (count == 0) {
      throw std::runtime_error("forage: no pixel of the floor image is of the nest zone " +
                               std::to_string(settings_->nestZone));
    }
    settings_->nestX = static_cast<float>(sx / count);
    settings_->nestY = static_cast<float>(sy / count);
    world.output().setResult("forageNestX", settings_->nestX);
    world.output().setResult("forageNestY", settings_->nestY);
  }

  void onCarry(const CarryEvent& event) override {
    if (event.pickedUp) {
      ++pickedUp_;
    } else {
      dropped_.push_back(event.tokenIndex);  // a delivery if it lies in the nest (onStep)
    }
  }

  void onStep(WorldView& world) override {
    // tokens a robot dropped in the nest this step are delivered, and go back to the floor
    // later (edits wait for onStep; a token that was placed or came back in the nest by
    // itself is no delivery)
    for (const int t : dropped_) {
      if (!world.tokenAlive()[t]) continue;
      if (world.groundZoneAt(world.tokenX()[t], world.tokenY()[t]) != settings_->nestZone) continue;
      world.removeToken(t, respawnDelay_);
      ++delivered_;
      ++total_;
    }
    dropped_.clear();
    // the carriers in orange
    for (int i = 0; i < world.robotCount(); ++i) {
      world.setRobotColour(i, world.robotCarrying()[i] >= 0 ? kCarryingColour
                                                            : kRobotDefaultColour);
    }
    if (stopAfter_ > 0 && total_ >= stopAfter_ && !world.stopRequested()) {
      world.stopRun("forage: " + std::to_string(total_) + " tokens delivered (gForageStopAfter)");
    }
  }

  void onEpoch(WorldView& world, int64_t epoch) override {
    int carried = 0;
    for (int i = 0; i < world.robotCount(); ++i) carried += world.robotCarrying()[i] >= 0;
    if (csv_) {
      csv_->addRow({std::to_string(epoch), std::to_string(world.iteration()),
                    std::to_string(delivered_), std::to_string(total_), std::to_string(carried)});
      csv_->flush();
    }
    delivered_ = 0;
  }

  void onEnd(WorldView& world) override {
    world.output().setResult("forageTokensDelivered", static_cast<double>(total_));
    world.output().setResult("forageTokensPickedUp", static_cast<double>(pickedUp_));
    if (csv_) csv_->flush();
  }

 private:
  std::shared_ptr<Settings> settings_;
  int64_t stopAfter_ = 0, respawnDelay_ = 1;
  int64_t delivered_ = 0, total_ = 0, pickedUp_ = 0;  // this epoch, the run, the run
  std::vector<int> dropped_;  // tokens dropped this step (onCarry), in event order
  std::unique_ptr<CsvFile> csv_;
};

}  // namespace
}  // namespace swarmsim::forage

SWARMSIM_PLUGIN(forage, "central-place foraging: robots carry tokens to a nest on the floor",
                swarmsim::forage::forageKeys, swarmsim::forage::ForagePlugin)
