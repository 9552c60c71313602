// ray_caster.h — ray sensors: a fast caster and the exact reference it is tested against.
#pragma once

#include <cstdint>

#include "swarmsim/sensors.h"
#include "world/arena.h"
#include "world/grid.h"

namespace swarmsim {

// the circles a ray can hit this step (robots and live tokens)
struct RayScene {
  const float* robotX = nullptr;
  const float* robotY = nullptr;
  int robotCount = 0;
  float robotRadius = 16;
  const UniformGrid* robotGrid = nullptr;  // robot centres, rebuilt each step
  const float* tokenX = nullptr;
  const float* tokenY = nullptr;
  const int32_t* tokenType = nullptr;
  int tokenCount = 0;
  float tokenRadius = 4;
  const UniformGrid* tokenGrid = nullptr;  // live token centres only
};

class RayCaster {
 public:
  RayCaster(const Arena& arena, float maxRange);
  // the first hit along origin + t * (dx, dy), (dx, dy) a unit vector, 0 <= t <= range; circles
  // are solid discs, robot IGNORE (the ray's own robot) is skipped; ties go to walls, then
  // robots, then tokens, then the lowest index
  RayHit cast(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
              int ignoreRobot) const;

 private:
  const Arena& arena_;
  float maxRange_;
};

// the exact reference: pixel-exact marching over the wall bitmap (the entry point of the first
// wall pixel square along the ray) and exact ray-circle intersection against every circle.
RayHit castReference(const Arena& arena, const RayScene& scene, float ox, float oy, float dx,
                     float dy, float range, int ignoreRobot);

}  // namespace swarmsim
