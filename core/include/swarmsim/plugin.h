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
//                robot's energy, then controller[i]->onConsume(...) and observers' onConsume
//     world      respawn timers, season change
//     observe    plugin->onStep(world) and other observers (single-threaded, world-level logic)
//                every logEpoch iterations: onEpoch(world, epoch)
//   plugin->onEnd(world)
//
// Rules for determinism: control() touches only its own robot's state and ctx.rng; anything
// that couples robots (communication, selection) belongs in onStep, which sees the whole world.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/config.h"
#include "swarmsim/output.h"
#include "swarmsim/rng.h"
#include "swarmsim/sensors.h"
#include "swarmsim/world_params.h"

namespace swarmsim {

inline constexpr int kPluginApiVersion = 2;

// what a controller asks for this step; the engine clamps to the maxima of WorldParams
struct Actuators {
  float translation = 0;  // px / iteration, may be negative
  float rotation = 0;     // degrees / iteration
};

enum class RobotStatus : uint8_t { Stopped = 0, Active = 1 };

// one robot's own data, handed to its controller
struct RobotContext {
  int robot = 0;
  int64_t iteration = 0;
  Rng* rng = nullptr;          // this robot's own stream
  double* energy = nullptr;    // this robot's energy account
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

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void control(const RobotSensors& sensors, Actuators& out, RobotContext& ctx) = 0;
  // the token's value has already been added to *ctx.energy
  virtual void onConsume(const Consumption& /*event*/, RobotContext& /*ctx*/) {}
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
  virtual int64_t season() const = 0;
  virtual int positiveType() const = 0;
  virtual double tokenValue(int type) const = 0;
  virtual int activeTokens(int type) const = 0;
  virtual RunOutput& output() = 0;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onStart(WorldView& /*world*/) {}
  virtual void onConsume(const Consumption& /*event*/) {}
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
#define SWARMSIM_PLUGIN(NAME, DESCRIPTION, KEYS_FN, CLASS)                                    \
  SWARMSIM_PLUGIN_EXPORT const swarmsim::PluginDescriptor* swarmsim_plugin_descriptor() {     \
    static const swarmsim::PluginDescriptor descriptor{                                       \
        swarmsim::kPluginApiVersion, #NAME, DESCRIPTION, &KEYS_FN,                            \
        [](const swarmsim::PluginEnv& env) -> std::unique_ptr<swarmsim::Plugin> {             \
          return std::make_unique<CLASS>(env);                                                \
        }};                                                                                   \
    return &descriptor;                                                                       \
  }
