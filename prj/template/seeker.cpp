// seeker — a tiny token seeker, the example controller of the template project.
//
// Unlike wander, which ignores tokens, a seeker steers towards the nearest token any of its rays
// sees. It turns away from a wall or robot close ahead, and when it sees nothing it drives a
// slow curve so that it sweeps the arena. The ray layout comes from the configuration.
//
// The plugin also shapes its world from onStart and onStep (plugin.h, WorldView), each part
// off unless its key is set, to show the world-level API (plugins/forage shows the rest):
//   - gSeekerSwapEvery: every N iterations the two first types swap values (setTokenValue: a
//     value schedule the plugin owns instead of the built-in seasons);
//   - gSeekerPlaceBackAfter: a consumed token does not respawn by itself (setRespawnDelay
//     -1); the plugin puts it back N iterations later, in the arena's middle half (tokenFits,
//     placeToken), its own choice of where and when;
//   - gSeekerShuffleEvery: every N iterations one token on the floor jumps elsewhere
//     (moveToken);
//   - gSeekerStuckSteps: a robot that has not moved for N iterations is teleported to a free
//     place (robotFits, teleportRobot).
#include <cmath>
#include <deque>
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
      intKey("gSeekerSwapEvery", 0, 0, 1e9,
             "every N iterations token types 0 and 1 swap values (0: the built-in seasons)"),
      intKey("gSeekerPlaceBackAfter", 0, 0, 1e9,
             "the plugin puts a consumed token back in the arena's middle half N iterations "
             "later, instead of the engine's respawn (0: the engine's)"),
      intKey("gSeekerShuffleEvery", 0, 0, 1e9,
             "every N iterations one token on the floor moves to a random free place (0: never)"),
      intKey("gSeekerStuckSteps", 0, 0, 1e9,
             "a robot that has not moved for N iterations is teleported (0: never)"),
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
        avoidDistance_(static_cast<float>(env.config.getReal("gSeekerAvoidDistance"))),
        swapEvery_(env.config.getInt("gSeekerSwapEvery")),
        placeBackAfter_(env.config.getInt("gSeekerPlaceBackAfter")),
        shuffleEvery_(env.config.getInt("gSeekerShuffleEvery")),
        stuckSteps_(env.config.getInt("gSeekerStuckSteps")),
        rng_(Rng::stream(env.seed, StreamKind::PluginWorld, 1u << 20)) {}

  std::unique_ptr<Controller> makeController(int /*robot*/) override {
    return std::make_unique<SeekerController>(rays_, maxSpeed_, maxTurnDeg_, cruiseDeg_,
                                              avoidDistance_);
  }

  void onStart(WorldView& world) override {
    // the plugin's own respawn: no type comes back by itself
    if (placeBackAfter_ > 0) {
      for (int type = 0; type < world.params().tokenTypes; ++type) world.setRespawnDelay(type, -1);
    }
    lastX_.assign(world.x(), world.x() + world.robotCount());
    lastY_.assign(world.y(), world.y() + world.robotCount());
    still_.assign(static_cast<size_t>(world.robotCount()), 0);
  }

  // a world-level result in run.json: tokens collected over the whole run
  void onConsume(const Consumption& event) override {
    ++collected_;
    if (placeBackAfter_ > 0) due_.push_back({event.iteration + placeBackAfter_, event.tokenIndex});
  }

  void onStep(WorldView& world) override {
    const int64_t t = world.iteration();
    const WorldParams& p = world.params();
    // the value schedule: types 0 and 1 swap values every swapEvery_ iterations
    if (swapEvery_ > 0 && p.tokenTypes >= 2 && (t + 1) % swapEvery_ == 0) {
      const bool swapped = ((t + 1) / swapEvery_) % 2 == 1;
      world.setTokenValue(0, swapped ? p.tokenNegativeValue : p.tokenValue);
      world.setTokenValue(1, swapped ? p.tokenValue : p.tokenNegativeValue);
    }
    // consumed tokens back in the middle half of the arena, when due (a few tries each)
    while (!due_.empty() && due_.front().iteration <= t) {
      for (int tries = 0; tries < 50; ++tries) {
        const float x = static_cast<float>(rng_.uniform(0.25 * p.width, 0.75 * p.width));
        const float y = static_cast<float>(rng_.uniform(0.25 * p.height, 0.75 * p.height));
        if (!world.tokenFits(x, y, -1)) continue;
        world.placeToken(due_.front().token, x, y);
        break;
      }
      due_.pop_front();  // (no room after 50 tries: it stays off the floor)
    }
    // one token on the floor jumps elsewhere
    if (shuffleEvery_ > 0 && (t + 1) % shuffleEvery_ == 0 && world.tokenCount() > 0) {
      const int token = static_cast<int>(rng_.below(static_cast<uint64_t>(world.tokenCount())));
      const float x = static_cast<float>(rng_.uniform(0, p.width));
      const float y = static_cast<float>(rng_.uniform(0, p.height));
      if (world.tokenAlive()[token] && world.tokenFits(x, y, token)) world.moveToken(token, x, y);
    }
    // robots stuck in place for stuckSteps_ iterations go somewhere free
    if (stuckSteps_ > 0) {
      for (int i = 0; i < world.robotCount(); ++i) {
        const size_t r = static_cast<size_t>(i);
        const bool moved = world.x()[i] != lastX_[r] || world.y()[i] != lastY_[r];
        still_[r] = moved ? 0 : still_[r] + 1;
        if (still_[r] >= stuckSteps_) {
          const float x = static_cast<float>(rng_.uniform(0, p.width));
          const float y = static_cast<float>(rng_.uniform(0, p.height));
          if (world.robotFits(i, x, y)) {
            world.teleportRobot(i, x, y, static_cast<float>(rng_.uniform(0, 360)));
            ++teleported_;
            still_[r] = 0;
          }
        }
        lastX_[r] = world.x()[i];
        lastY_[r] = world.y()[i];
      }
    }
  }

  void onEnd(WorldView& world) override {
    world.output().setResult("seekerTokensCollected", static_cast<double>(collected_));
    world.output().setResult("seekerRobotsTeleported", static_cast<double>(teleported_));
  }

 private:
  struct Due {
    int64_t iteration;
    int token;
  };

  std::vector<RaySpec> rays_;
  float maxSpeed_, maxTurnDeg_, cruiseDeg_, avoidDistance_;
  int64_t swapEvery_, placeBackAfter_, shuffleEvery_, stuckSteps_;
  Rng rng_;  // the plugin's own stream (where tokens go back, which one jumps, teleports)
  long collected_ = 0, teleported_ = 0;
  std::deque<Due> due_;  // consumed tokens to put back, by iteration
  std::vector<float> lastX_, lastY_;
  std::vector<int64_t> still_;  // per robot, iterations in a row without moving
};

}  // namespace

SWARMSIM_PLUGIN(seeker, "template example: steers towards the nearest token in sight", seekerKeys,
                SeekerPlugin)
