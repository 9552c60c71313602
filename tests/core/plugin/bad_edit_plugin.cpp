// bad_edit_plugin.cpp — a real plugin library whose onStep asks, at iteration 3, for an edit
// the world refuses (robot 0 teleported outside the arena) and does not catch the
// WorldEditError: the run must fail with the plugin, the iteration and the reason named
// (world_hooks_test.cpp, through runExperiment).
#include "swarmsim/plugin.h"

namespace {

using namespace swarmsim;

std::vector<KeyDecl> noKeys() { return {}; }

class Still : public Controller {
 public:
  void control(const RobotSensors&, Actuators&, RobotContext&) override {}
};

class BadEdit : public Plugin {
 public:
  explicit BadEdit(const PluginEnv&) {}
  std::unique_ptr<Controller> makeController(int) override { return std::make_unique<Still>(); }
  void onStep(WorldView& world) override {
    if (world.iteration() == 3) world.teleportRobot(0, -50, -50, 0);
  }
};

}  // namespace

SWARMSIM_PLUGIN(bad_edit, "a plugin whose edit at iteration 3 the world refuses", noKeys, BadEdit)
