// wander_fast.cpp — wander's rule four robots at a time, for the speed of the benchmark runs.
//
// Not part of the example: a plugin needs only Controller::control (wander.cpp). The engine
// may also hand a plugin a range of robots at once (Plugin::controlRange); here four robots'
// readings go side by side in simd::Float4 lanes (core/simd/float4.h), and per ray the
// operations are wanderStep's, in its order, so each lane ends with the bits robot j's own
// step gives (tests/plugins/wander: RangesOfRobotsGetWhatEachRobotsControllerGives). The
// branches of the plain rule become lane selects: what a ray hits is a coin flip for the
// branch predictor, and one robot at a time the controllers took 30 ns a robot-step.
#include <algorithm>
#include <cstdint>

#include "simd/float4.h"
#include "wander.h"

namespace swarmsim::wander {

void fourWanderSteps(const WanderSettings& s, const float* preferredTurn,
                     const RobotSensors* sensors, Actuators* out, RobotContext* ctx) {
  using namespace simd;
  const Float4 zero = zero4(), one = splat(1.0f), minusOne = splat(-1.0f);
  const Float4 range = splat(sensors[0].range), half = splat(0.5f);
  const Int4 wall = splatInt(static_cast<int32_t>(HitKind::Wall));
  const Int4 robot = splatInt(static_cast<int32_t>(HitKind::Robot));
  const Int4 kindByte = splatInt(0xFF);
  Float4 pushRight = zero, pushLeft = zero, ahead = zero;
  const int rays = std::min(sensors[0].count, static_cast<int>(s.rays.size()));
  for (int k = 0; k < rays; ++k) {
    // ray k of the four robots: the distances, and the words holding the kinds (the padding
    // bytes after a kind masked off)
    Float4 distance;
    Int4 kindWord;
    loadColumns(&sensors[0][k], &sensors[1][k], &sensors[2][k], &sensors[3][k], distance,
                kindWord);
    const Int4 kind = kindWord & kindByte;
    const Mask4 obstacle = (kind == wall) | (kind == robot);
    // closeness: clamp(1 - distance / range, 0, 1)^2 for an obstacle, else +0
    const Float4 nearness = min(max(one - distance / range, zero), one);
    const Float4 closeness = keep(obstacle, nearness * nearness);
    const RayGeometry& ray = s.rays[static_cast<size_t>(k)];
    const Float4 push = closeness * splat(ray.frontness);
    const Float4 hitLateral = splat(ray.lateral) + distance * splat(ray.sinAngle);
    pushLeft = pushLeft + keep(hitLateral > zero, push);
    pushRight = pushRight + keep(hitLateral < zero, push);
    // (a ray not looking ahead offers +0, which leaves the maximum as it is)
    ahead = max(ahead, keep(splat(ray.cosAngle) > half, closeness));
  }

  // the escape, the turn and the speeds, as wanderStep's
  const Float4 side = pushRight - pushLeft;
  const Mask4 right = side > zero, left = side < zero;
  const Float4 escape = select(right, one, select(left, minusOne, load(preferredTurn)));
  const Float4 turn = min(max(side + ahead * escape, minusOne), one);
  alignas(16) float translation[4], rotation[4], noise[4] = {0, 0, 0, 0};
  storeAligned(translation, splat(s.maxTranslation * s.speedFraction) * (one - ahead));
  if (s.noiseDeg > 0) {
    for (int j = 0; j < 4; ++j)
      noise[j] = static_cast<float>(s.noiseDeg * ctx[j].rng->zigguratNormal());
  }
  const Float4 limit = splat(s.maxRotationDeg);
  storeAligned(rotation, min(max(splat(s.maxRotationDeg * s.turnGain) * turn + loadAligned(noise),
                                 zero - limit),
                             limit));
  for (int j = 0; j < 4; ++j) out[j] = Actuators{translation[j], rotation[j]};
}

}  // namespace swarmsim::wander
