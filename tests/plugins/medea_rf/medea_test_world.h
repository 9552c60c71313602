// medea_test_world.h — a small WorldView for plugin tests without the engine.
//
// Robots sit where the test puts them; neighbours are found by brute force; the test drives
// the step loop itself (control of every robot, then onStep), as the engine would.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "medea_params.h"
#include "medea_plugin.h"
#include "plugin_test_support.h"
#include "swarmsim/config.h"
#include "swarmsim/plugin.h"

namespace swarmsim::medea::testing {

using TestOutput = swarmsim::testing::ScratchRunOutput;

// a validated Config of the plugin's keys from properties TEXT (defaults for the rest)
inline Config medeaConfig(const std::string& text) {
  Schema schema;
  schema.add(medeaKeys());
  return validate(schema, parsePropertiesText(text, "test.properties", "."));
}

class TestWorld : public WorldView {
 public:
  TestWorld(WorldParams params, const std::string& properties, const std::string& name,
            uint64_t seed = 1)
      : params_(std::move(params)),
        config_(medeaConfig(properties)),
        output_("medea_rf-" + name),
        x_(static_cast<size_t>(params_.robotCount), 0.0f),
        y_(static_cast<size_t>(params_.robotCount), 0.0f),
        heading_(static_cast<size_t>(params_.robotCount), 0.0f),
        energy_(static_cast<size_t>(params_.robotCount), 0.0),
        status_(static_cast<size_t>(params_.robotCount), RobotStatus::Active),
        rays_(static_cast<size_t>(params_.rays.size())) {
    PluginEnv env{config_, params_, seed, output_};
    plugin = std::make_unique<MedeaPlugin>(env);
    for (int robot = 0; robot < params_.robotCount; ++robot) {
      controllers.push_back(plugin->makeController(robot));
      rngs.push_back(Rng::stream(seed, StreamKind::Robot, static_cast<uint64_t>(robot)));
    }
    plugin->onStart(*this);
  }

  // one iteration: every robot's control (what see() or seeEach() set), then the plugin's
  // onStep; with CUTS, the control through the plugin's controlRange, the robots cut into
  // ranges at those robots (say {3, 7}: [0, 3), [3, 7), [7, n)), as the engine's threads would
  void step(const std::vector<int>& cuts = {}) {
    const int n = params_.robotCount;
    last.assign(static_cast<size_t>(n), Actuators{});
    std::vector<RobotSensors> sensors;
    std::vector<RobotContext> contexts;
    for (int robot = 0; robot < n; ++robot) {
      const size_t r = static_cast<size_t>(robot);
      const std::vector<RayHit>& hits = each_.empty() ? rays_ : each_[r];
      sensors.push_back({hits.data(), static_cast<int>(hits.size()), params_.sensorRange});
      contexts.push_back({robot, iteration_, &rngs[r], &energy_[r], &status_[r], x_[r], y_[r], 0});
    }
    if (cuts.empty()) {
      for (int robot = 0; robot < n; ++robot) {
        const size_t r = static_cast<size_t>(robot);
        controllers[r]->control(sensors[r], last[r], contexts[r]);
      }
    } else {
      std::vector<int> bounds = {0};
      bounds.insert(bounds.end(), cuts.begin(), cuts.end());
      bounds.push_back(n);
      for (size_t k = 0; k + 1 < bounds.size(); ++k) {
        const int b = bounds[k], e = bounds[k + 1];
        plugin->controlRange(b, e, sensors.data() + b, last.data() + b, contexts.data() + b);
      }
    }
    // the consume phase: each token given to consumeNext credited, then told to the robot's
    // controller and to the plugin
    for (const Consumption& c : consumptions_) {
      const size_t r = static_cast<size_t>(c.robot);
      energy_[r] += c.value;
      Consumption event = c;
      event.iteration = iteration_;
      controllers[r]->onConsume(event, contexts[r]);
      plugin->onConsume(event);
    }
    consumptions_.clear();
    plugin->onStep(*this);
    ++iteration_;
  }
  // ROBOT consumes a token of TYPE and VALUE in the next step
  void consumeNext(int robot, int type, double value) {
    consumptions_.push_back(Consumption{robot, type, 0, value, 0});
  }
  // what every robot's rays see from now on
  void see(const std::vector<RayHit>& hits) {
    rays_ = hits;
    each_.clear();
  }
  // what each robot's rays see from now on (one list of readings per robot)
  void seeEach(std::vector<std::vector<RayHit>> hits) { each_ = std::move(hits); }
  void place(int robot, float px, float py) {
    x_[static_cast<size_t>(robot)] = px;
    y_[static_cast<size_t>(robot)] = py;
  }

  // WorldView
  const WorldParams& params() const override { return params_; }
  int64_t iteration() const override { return iteration_; }
  int robotCount() const override { return params_.robotCount; }
  const float* x() const override { return x_.data(); }
  const float* y() const override { return y_.data(); }
  const float* headingDeg() const override { return heading_.data(); }
  double* energy() override { return energy_.data(); }
  const RobotStatus* status() const override { return status_.data(); }
  void neighbors(int robot, float radius, std::vector<int>& out) const override {
    out.clear();
    const size_t r = static_cast<size_t>(robot);
    for (size_t other = 0; other < x_.size(); ++other) {
      if (other == r) continue;
      const float dx = x_[other] - x_[r];
      const float dy = y_[other] - y_[r];
      if (dx * dx + dy * dy <= radius * radius) out.push_back(static_cast<int>(other));
    }
  }
  int64_t season() const override { return params_.seasonAt(iteration_); }
  int positiveType() const override { return params_.positiveTypeAt(iteration_); }
  double tokenValue(int type) const override { return params_.tokenValueAt(type, iteration_); }
  int activeTokens(int /*type*/) const override { return params_.tokenCount; }
  RunOutput& output() override { return output_; }

  std::unique_ptr<MedeaPlugin> plugin;
  std::vector<std::unique_ptr<Controller>> controllers;
  std::vector<Rng> rngs;
  std::vector<Actuators> last;
  TestOutput& testOutput() { return output_; }

 private:
  WorldParams params_;
  Config config_;
  TestOutput output_;
  std::vector<float> x_, y_, heading_;
  std::vector<double> energy_;
  std::vector<RobotStatus> status_;
  std::vector<RayHit> rays_;
  std::vector<std::vector<RayHit>> each_;
  std::vector<Consumption> consumptions_;
  int64_t iteration_ = 0;
};

// world parameters of MODEL.md §10 for N robots
inline WorldParams testParams(int robots) {
  WorldParams params;
  params.robotCount = robots;
  params.rays = parseSensorLayout(kDefaultSensorLayout);
  params.tokenCount = 625;
  params.tokenValue = 625;
  params.maxIterations = 100;
  params.logEpoch = 10;
  return params;
}

}  // namespace swarmsim::medea::testing
