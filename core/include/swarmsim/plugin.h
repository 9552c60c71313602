// swarmsim/plugin.h — the API a controller plugin author reads first.
//
// A plugin is a shared library (CMake: swarmsim_add_plugin) holding one SWARMSIM_PLUGIN(...)
// registration. The engine loads it with dlopen when a properties file says
// `gController = NAME`, validates the plugin's declared keys like its own, then:
//
//   plugin = create(env)                      once per run
//   plugin->makeController(i) for each robot  once per run, in robot order
//   plugin->onStart(world)
//   each iteration t:
//     sense      the engine casts every robot's rays against the state at t
//     control    controller[i]->control(sensors_i, actuators_i, ctx_i)   (may run in parallel;
//                or plugin->controlRange(...) over ranges of robots, see Plugin)
//     move       the engine integrates speeds, resolves collisions (order-independent)
//     consume    tokens under robot bodies are consumed; the token value is credited to the
//                robot's energy, then controller[i]->onConsume(...) and observers' onConsume;
//                then carryable tokens are dropped and picked up as Actuators::grip asks
//                (controller[i]->onCarry, observers' onCarry)
//     world      respawn timers, season change
//     observe    plugin->onStep(world) and other observers (single-threaded, world-level logic)
//                every logEpoch iterations: onEpoch(world, epoch)
//                the run ends here when a hook called world.stopRun(reason)
//   plugin->onEnd(world)
//
// Rules for determinism: control() touches only its own robot's state and ctx.rng; anything
// that couples robots (communication, selection) belongs in onStep, which sees the whole world.
//
// Shaping the world (WorldView's edits: tokens placed, moved, removed; token values; respawn
// delays; robots teleported and coloured; the run stopped) is allowed from onStart, onStep and
// onEpoch only, which run on one thread, the plugin first, then the other observers in the
// order added. An edit takes effect at once, in the order made: onStart's before the first
// sense, onStep's and onEpoch's in the observe phase of iteration t, after respawn and before
// the counter moves on, so the sense of t + 1 sees them. An edit the world cannot take (a
// token on a wall, outside the arena, over a robot or another token; a robot into a wall or
// another robot; an index out of range; an edit from another hook) throws WorldEditError with
// one line saying why; check first with tokenFits / robotFits, or catch it. Left uncaught, it
// ends the run: run.json says `status: failed` and the error, swarmsim exits 1. (On more than
// one thread a large swarm's sense of t + 1 runs beside the observe phase; a token or robot
// edit waits for it and has it done again after the hooks: the same results, less overlap.)
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/config.h"
#include "swarmsim/output.h"
#include "swarmsim/rng.h"
#include "swarmsim/sensors.h"
#include "swarmsim/world_params.h"

namespace swarmsim {

// 3: WorldView reads tokens and shapes the world (see above), WorldEditError; carryable
// tokens (Grip, CarryEvent, onCarry); the ground sensor (RobotSensors::groundColour, zone)
// 4: WorldView::neighbourLists (every robot's neighbours at once, NeighbourLists)
inline constexpr int kPluginApiVersion = 4;

// an edit of the world refused (see above); what() is one line
class WorldEditError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// a robot's display colour in snapshots (0xRRGGBB) until setRobotColour changes it
inline constexpr uint32_t kRobotDefaultColour = 0x2060E0;

// what a robot does with carryable tokens (gCarriedTokenTypes) this step
enum class Grip : int32_t {  // (four bytes: Actuators has no padding)
  Keep = 0,                  // nothing
  PickUp = 1,  // pick up the nearest carryable token its body touches, when it holds none
  Drop = 2,    // put the token it holds on the floor just behind it, when there is room
};

// what a controller asks for this step; the engine clamps to the maxima of WorldParams
struct Actuators {
  float translation = 0;  // px / iteration, may be negative
  float rotation = 0;     // degrees / iteration
  Grip grip = Grip::Keep;
};

enum class RobotStatus : uint8_t { Stopped = 0, Active = 1 };

// one robot's own data, handed to its controller
struct RobotContext {
  int robot = 0;
  int64_t iteration = 0;
  Rng* rng = nullptr;             // this robot's own stream
  double* energy = nullptr;       // this robot's energy account
  RobotStatus* status = nullptr;  // drawn filled when Active, hollow when Stopped
  float x = 0, y = 0, headingDeg = 0;
};

struct Consumption {
  int robot = 0;
  int tokenType = 0;
  int tokenIndex = 0;
  double value = 0;  // the value credited (the season's value of that type)
  int64_t iteration = 0;
};

// a carryable token picked up or dropped (the consume phase, after the consumptions)
struct CarryEvent {
  int robot = 0;
  int tokenType = 0;
  int tokenIndex = 0;
  bool pickedUp = true;  // false: dropped
  float x = 0, y = 0;    // where the token was picked up, or where it now lies
  int64_t iteration = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) = 0;
  // the token's value has already been added to *ctx.energy
  virtual void onConsume(const Consumption& /*event*/, RobotContext& /*ctx*/) {}
  virtual void onCarry(const CarryEvent& /*event*/, RobotContext& /*ctx*/) {}
};

// every robot's neighbours within one radius at once (WorldView::neighbourLists): robot r's
// robots in range are ids[start[r], start[r + 1]), ascending (what neighbors gives it)
struct NeighbourLists {
  std::span<const int32_t> start;  // one more than robots
  std::span<const int32_t> ids;
  // robot ROBOT's robots in range, ascending
  std::span<const int32_t> of(int robot) const {
    const size_t r = static_cast<size_t>(robot);
    return ids.subspan(static_cast<size_t>(start[r]), static_cast<size_t>(start[r + 1] - start[r]));
  }
};

// the storage behind a NeighbourLists, refilled by each call (IDS may be longer than used)
struct NeighbourListStore {
  std::vector<int32_t> start, ids;
  NeighbourLists view() const {
    const size_t used = start.empty() ? 0 : static_cast<size_t>(start.back());
    return {start, std::span<const int32_t>(ids).first(used)};
  }
};

// the world as observers see it (positions, energies, neighbour queries, season)
class WorldView {
 public:
  virtual ~WorldView() = default;
  virtual const WorldParams& params() const = 0;
  virtual int64_t iteration() const = 0;
  virtual int robotCount() const = 0;
  virtual const float* x() const = 0;
  virtual const float* y() const = 0;
  virtual const float* headingDeg() const = 0;
  virtual double* energy() = 0;
  virtual const RobotStatus* status() const = 0;
  // robots other than ROBOT whose centre lies within RADIUS px of ROBOT's centre, ascending.
  // For the world-level hooks (onStep, onEpoch...), which run on one thread; not for
  // Controller::control, which runs in parallel
  virtual void neighbors(int robot, float radius, std::vector<int>& out) const = 0;
  // every robot's robots within RADIUS px at once (each list the one neighbors gives), valid
  // until the next call or the iteration's end; for the same hooks as neighbors. A hook that
  // asks for every robot's neighbours asks for them here: the engine finds a large swarm's
  // cell by cell, each pair once (the default: neighbors robot by robot)
  virtual NeighbourLists neighbourLists(float radius) const;
  // the built-in season clock (WorldParams::seasonAt): season and its positive type
  virtual int64_t season() const = 0;
  virtual int positiveType() const = 0;
  // what a token of TYPE is worth when consumed now: the value setTokenValue gave it, else the
  // season's (WorldParams::tokenValueAt)
  virtual double tokenValue(int type) const = 0;
  virtual int activeTokens(int type) const = 0;
  virtual RunOutput& output() = 0;

  // tokens: tokenCount() of them, gTokenCount of each type in type-major order (token k is of
  // type k / gTokenCount); index k in every array is token k. alive: 1 on the floor (rays see
  // it, robots consume it), 0 off it (consumed and waiting, or removed). A token off the floor
  // keeps the centre it last had
  virtual int tokenCount() const { return 0; }
  virtual const float* tokenX() const { return nullptr; }
  virtual const float* tokenY() const { return nullptr; }
  virtual const int32_t* tokenType() const { return nullptr; }
  virtual const uint8_t* tokenAlive() const { return nullptr; }
  // per token: the robot carrying it (-1 none; a carried token is off the floor, hidden from
  // rays, its centre its carrier's); per robot: the token it carries (-1 none)
  virtual const int32_t* tokenCarrier() const { return nullptr; }
  virtual const int32_t* robotCarrying() const { return nullptr; }
  // whether a token centred at (X, Y) would lie inside the arena, off every wall, and overlap
  // no robot and no token on the floor (IGNORE: a token not counted, -1 none)
  virtual bool tokenFits(float /*x*/, float /*y*/, int /*ignore*/) const { return false; }
  // token TOKEN, off the floor, appears at (X, Y) (a respawn it waited for is cancelled)
  virtual void placeToken(int /*token*/, float /*x*/, float /*y*/) { refuse("placeToken"); }
  // token TOKEN, on the floor, moves to (X, Y)
  virtual void moveToken(int /*token*/, float /*x*/, float /*y*/) { refuse("moveToken"); }
  // token TOKEN, on the floor, leaves it; RESPAWNAFTER >= 1: it reappears at a random free
  // place from iteration t + 1 + RESPAWNAFTER on (removed at t; as if consumed at t + 1), -1:
  // only when placeToken puts it back
  virtual void removeToken(int /*token*/, int64_t /*respawnAfter*/) { refuse("removeToken"); }
  // from the next consumption on, a token of TYPE is worth VALUE (whatever the season); the
  // plugin owns the schedule: set it again whenever it changes
  virtual void setTokenValue(int /*type*/, double /*value*/) { refuse("setTokenValue"); }
  // a token of TYPE consumed from now on reappears DELAY >= 1 iterations later at a random free
  // place (consumed at t, back at t + DELAY: gTokenRespawnDelay, the default), or, -1, only
  // when placeToken puts it back
  virtual void setRespawnDelay(int /*type*/, int64_t /*delay*/) { refuse("setRespawnDelay"); }

  // whether robot ROBOT centred at (X, Y) would lie inside the arena, off every wall, and
  // overlap no other robot and no token on the floor
  virtual bool robotFits(int /*robot*/, float /*x*/, float /*y*/) const { return false; }
  // robot ROBOT jumps to (X, Y), facing HEADINGDEG (into [0, 360))
  virtual void teleportRobot(int /*robot*/, float /*x*/, float /*y*/, float /*headingDeg*/) {
    refuse("teleportRobot");
  }
  // robot ROBOT is drawn in snapshots with RGB (0xRRGGBB; kRobotDefaultColour at first)
  virtual void setRobotColour(int /*robot*/, uint32_t /*rgb*/) { refuse("setRobotColour"); }
  virtual const uint32_t* robotColour() const { return nullptr; }

  // the floor under (X, Y), as a ground sensor there would read it (RobotSensors): colour
  // 0xRRGGBB (white without gGroundImageFilename) and zone (-1 without gGroundPalette)
  virtual uint32_t groundColourAt(float /*x*/, float /*y*/) const { return 0xFFFFFF; }
  virtual int groundZoneAt(float /*x*/, float /*y*/) const { return -1; }

  // the run ends after this iteration's observe phase (onStart: before the first step), then
  // onEnd as usual; run.json says `status: complete` and `stopped_by: REASON` (the first
  // reason given counts). REASON: one line, not empty
  virtual void stopRun(const std::string& /*reason*/) { refuse("stopRun"); }
  virtual bool stopRequested() const { return false; }

 protected:
  // (the defaults above are those of a world that is not the engine's, a test's: it has no
  // tokens and refuses every edit; the engine's world overrides them all)
  [[noreturn]] static void refuse(const char* edit) {
    throw WorldEditError(std::string(edit) + ": this world cannot be edited");
  }

 private:
  mutable NeighbourListStore defaultLists_;  // the default neighbourLists's
};

inline NeighbourLists WorldView::neighbourLists(float radius) const {
  // robot by robot
  NeighbourListStore& lists = defaultLists_;
  lists.start.assign(1, 0);
  lists.ids.clear();
  std::vector<int> found;
  for (int robot = 0; robot < robotCount(); ++robot) {
    neighbors(robot, radius, found);
    lists.ids.insert(lists.ids.end(), found.begin(), found.end());
    lists.start.push_back(static_cast<int32_t>(lists.ids.size()));
  }
  return lists.view();
}

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onStart(WorldView& /*world*/) {}
  virtual void onConsume(const Consumption& /*event*/) {}
  virtual void onCarry(const CarryEvent& /*event*/) {}
  virtual void onStep(WorldView& /*world*/) {}
  virtual void onEpoch(WorldView& /*world*/, int64_t /*epoch*/) {}  // epoch 1, 2, ...
  virtual void onEnd(WorldView& /*world*/) {}
};

// what create() receives
struct PluginEnv {
  const Config& config;
  const WorldParams& world;
  uint64_t seed;  // the run's master seed (derive streams with Rng::stream)
  RunOutput& output;
};

class Plugin : public Observer {
 public:
  virtual std::unique_ptr<Controller> makeController(int robot) = 0;
  // optional, for speed: a plugin whose controllers run faster side by side (mEDEA_rf steps
  // two robots' networks at once) says true, and the engine then calls controlRange instead
  // of each controller's control(). controlRange(begin, end, ...) must give each robot i of
  // [begin, end) exactly what controller[i]->control(sensors[i - begin], out[i - begin],
  // ctx[i - begin]) would, for any range: the engine splits the robots among threads as it
  // likes, and ranges run in parallel
  virtual bool controlsRanges() const { return false; }
  virtual void controlRange(int /*begin*/, int /*end*/, const RobotSensors* /*sensors*/,
                            Actuators* /*out*/, RobotContext* /*ctx*/) {}
};

struct PluginDescriptor {
  int apiVersion;
  const char* name;
  const char* description;
  std::vector<KeyDecl> (*keys)();
  std::unique_ptr<Plugin> (*create)(const PluginEnv& env);
};

}  // namespace swarmsim

#define SWARMSIM_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

// SWARMSIM_PLUGIN(wander, "Braitenberg obstacle avoider", wanderKeys, WanderPlugin)
// KEYS_FN: std::vector<swarmsim::KeyDecl>() listing every key the plugin reads.
// CLASS: a swarmsim::Plugin constructible from const swarmsim::PluginEnv&.
#define SWARMSIM_PLUGIN(NAME, DESCRIPTION, KEYS_FN, CLASS)                                \
  SWARMSIM_PLUGIN_EXPORT const swarmsim::PluginDescriptor* swarmsim_plugin_descriptor() { \
    static const swarmsim::PluginDescriptor descriptor{                                   \
        swarmsim::kPluginApiVersion, #NAME, DESCRIPTION, &KEYS_FN,                        \
        [](const swarmsim::PluginEnv& env) -> std::unique_ptr<swarmsim::Plugin> {         \
          return std::make_unique<CLASS>(env);                                            \
        }};                                                                               \
    return &descriptor;                                                                   \
  }
