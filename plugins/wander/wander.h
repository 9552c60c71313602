// wander.h — what wander.cpp (the rule, the plugin) and wander_fast.cpp (the same rule four
// robots at a time) share.
#pragma once

#include <vector>

#include "swarmsim/plugin.h"

namespace swarmsim::wander {

// a ray of the layout, with its direction worked out once
struct RayGeometry {
  float forward, lateral;  // origin in the robot frame (lateral > 0: right of the heading)
  float cosAngle, sinAngle;
  float frontness;  // how far ahead the ray looks: 0.5 (1 + cos), 1 straight ahead, 0 backwards
};

// the plugin's keys as numbers, and the layout, shared by every robot
struct WanderSettings {
  float maxTranslation = 0;  // px per step at full speed
  float maxRotationDeg = 0;  // degrees per step at most
  float speedFraction = 0;   // gWanderSpeed
  float turnGain = 0;        // gWanderTurnGain
  float noiseDeg = 0;        // gWanderNoiseDeg
  std::vector<RayGeometry> rays;
};

// the rule for one robot whose habit is PREFERREDTURN (-1 left, 1 right: its way out when
// both sides are equally blocked)
void wanderStep(const WanderSettings& s, float preferredTurn, const RobotSensors& sensors,
                Actuators& out, RobotContext& ctx);

// the same rule for four robots at once, robot j's readings, habit, actuators and context at
// index j, each robot's actuators to the bit what wanderStep gives it. Their readings must
// have the same count and range
void fourWanderSteps(const WanderSettings& s, const float* preferredTurn,
                     const RobotSensors* sensors, Actuators* out, RobotContext* ctx);

}  // namespace swarmsim::wander
