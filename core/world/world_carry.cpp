// world_carry.cpp — carryable tokens (gCarriedTokenTypes): robots drop and pick them up as their
// grips ask, and carry them. A carried token is off the floor: out of the ray grid (rays do not
// see it, nothing consumes it), its centre its robot's, drawn on the robot in snapshots.
#include <algorithm>
#include <cmath>

#include "simd/heading_trig.h"
#include "world/world.h"

namespace swarmsim {

void World::followCarriers() {
  for (int i = 0; i < params_.robotCount; ++i) {
    const int32_t t = robots_.carrying[i];
    if (t < 0) continue;
    tokens_.x[t] = robots_.x[i];
    tokens_.y[t] = robots_.y[i];
  }
}

void World::carry(const std::function<void(const CarryEvent&)>& onEvent) {
  if (!anyCarryable_) return;
  const int n = params_.robotCount;
  const float r = params_.robotRadius, rt = params_.tokenRadius;
  followCarriers();
  // drops: just behind the robot, its disc 1 px clear of the body, where a token fits
  for (int i = 0; i < n; ++i) {
    const int32_t t = robots_.carrying[i];
    if (robots_.grip[i] != Grip::Drop || t < 0) continue;
    const float back = r + rt + 1.0f;
    float c = 0, s = 0;
    headingCosSin(robots_.headingDeg[i], c, s);
    const float x = robots_.x[i] - back * c;
    const float y = robots_.y[i] - back * s;
    if (!tokenFits(x, y, -1)) continue;
    robots_.carrying[i] = -1;
    tokens_.carrier[t] = -1;
    putToken(t, x, y);
    onEvent(CarryEvent{i, tokens_.type[t], t, false, x, y, iteration_});
  }
  // pick-ups: every (token, robot) touch of a robot that asks and holds nothing
  claims_.clear();
  const float reach2 = (r + rt) * (r + rt);
  for (int i = 0; i < n; ++i) {
    if (robots_.grip[i] != Grip::PickUp || robots_.carrying[i] >= 0) continue;
    rayGrid_.forEachOverlapping(robots_.x[i], robots_.y[i], r, kTokenRank,
                                [&](int32_t key, float d2) {
                                  const int32_t t = RayGrid::indexOf(key);
                                  if (d2 < reach2 && params_.carryableType(tokens_.type[t]))
                                    claims_.push_back({t, d2, i});
                                });
  }
  if (claims_.empty()) return;
  // a token to its nearest robot (ties: lowest index), each token once
  keepNearestClaims(claims_);
  // a robot takes its nearest (ties: lowest index), in robot order
  std::sort(claims_.begin(), claims_.end(), [](const Claim& a, const Claim& b) {
    if (a.robot != b.robot) return a.robot < b.robot;
    if (a.distance2 != b.distance2) return a.distance2 < b.distance2;
    return a.token < b.token;
  });
  for (size_t k = 0; k < claims_.size(); ++k) {
    const Claim& c = claims_[k];
    if (k > 0 && claims_[k - 1].robot == c.robot) continue;
    const float x = tokens_.x[c.token], y = tokens_.y[c.token];
    takeToken(c.token);
    robots_.carrying[c.robot] = c.token;
    tokens_.carrier[c.token] = c.robot;
    tokens_.x[c.token] = robots_.x[c.robot];
    tokens_.y[c.token] = robots_.y[c.robot];
    onEvent(CarryEvent{c.robot, tokens_.type[c.token], c.token, true, x, y, iteration_});
  }
}

}  // namespace swarmsim
