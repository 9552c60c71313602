// world_edit.cpp — the plugins' edits of the world: tokens placed, moved, removed; token values
// and respawn delays per type; robots teleported. Each is checked against the state as it is
// and applied at once (Simulation allows them in the observe phase only, plugin.h).
#include <algorithm>
#include <cmath>
#include <string>

#include "world/world.h"

namespace swarmsim {

namespace {

constexpr const char* kTokenSpotTaken =
    ": outside the arena, on a wall, or over a robot or a token";

std::string point(float x, float y) {
  return "(" + formatNumber(x) + ", " + formatNumber(y) + ")";
}

}  // namespace

void World::checkToken(int32_t token, const char* edit) const {
  if (token < 0 || static_cast<size_t>(token) >= tokens_.x.size()) {
    throw WorldEditError(std::string(edit) + ": no token " + std::to_string(token) + " (tokens 0-" +
                         std::to_string(static_cast<long>(tokens_.x.size()) - 1) + ")");
  }
}

void World::checkRobot(int robot, const char* edit) const {
  if (robot < 0 || robot >= params_.robotCount) {
    throw WorldEditError(std::string(edit) + ": no robot " + std::to_string(robot) + " (robots 0-" +
                         std::to_string(params_.robotCount - 1) + ")");
  }
}

void World::checkType(int type, const char* edit) const {
  if (type < 0 || type >= params_.tokenTypes) {
    throw WorldEditError(std::string(edit) + ": no token type " + std::to_string(type) +
                         " (types 0-" + std::to_string(params_.tokenTypes - 1) + ")");
  }
}

bool World::tokenFits(float x, float y, int32_t ignore) const {
  // inside the arena and off the walls (the arena counts its outside as wall)
  const float rt = params_.tokenRadius;
  if (!std::isfinite(x) || !std::isfinite(y) || !arena_.clearanceAtLeast(x, y, rt)) return false;
  // no token on the floor and no robot within the sum of radii (the grid's own test)
  bool free = true;
  rayGrid_.forEachOverlapping(x, y, rt, kTokenRank, [&](int32_t key, float) {
    if (RayGrid::indexOf(key) != ignore) free = false;
  });
  if (!free) return false;
  rayGrid_.forEachOverlapping(x, y, rt, kRobotRank, [&](int32_t, float) { free = false; });
  return free;
}

bool World::robotFits(int robot, float x, float y) const {
  // inside the arena and off the walls, as a move checks it
  const float r = params_.robotRadius;
  if (!std::isfinite(x) || !std::isfinite(y) || !arena_.clearanceAtLeast(x, y, r)) return false;
  // no other robot closer than a diameter (as a move), no token on the floor under the body
  for (int j = 0; j < params_.robotCount; ++j) {
    if (j == robot) continue;
    const float dx = robots_.x[j] - x, dy = robots_.y[j] - y;
    if (dx * dx + dy * dy < 4 * r * r) return false;
  }
  bool free = true;
  rayGrid_.forEachOverlapping(x, y, r, kTokenRank, [&](int32_t, float) { free = false; });
  return free;
}

void World::placeToken(int32_t token, float x, float y) {
  nextSensePrepared_ = false;
  checkToken(token, "placeToken");
  if (tokens_.alive[token]) {
    throw WorldEditError("placeToken: token " + std::to_string(token) +
                         " is on the floor already (moveToken moves it)");
  }
  if (tokens_.carrier[token] >= 0) {
    throw WorldEditError("placeToken: token " + std::to_string(token) + " is carried by robot " +
                         std::to_string(tokens_.carrier[token]));
  }
  if (!tokenFits(x, y, -1)) {
    throw WorldEditError("placeToken: token " + std::to_string(token) + " cannot go to " +
                         point(x, y) + kTokenSpotTaken);
  }
  // (a respawn it waited for would put it on the floor twice)
  const auto pending = std::find_if(respawns_.begin(), respawns_.end(),
                                    [&](const PendingRespawn& p) { return p.token == token; });
  if (pending != respawns_.end()) respawns_.erase(pending);
  putToken(token, x, y);
}

void World::moveToken(int32_t token, float x, float y) {
  nextSensePrepared_ = false;
  checkToken(token, "moveToken");
  if (!tokens_.alive[token]) {
    throw WorldEditError("moveToken: token " + std::to_string(token) +
                         " is not on the floor (placeToken puts it there)");
  }
  if (!tokenFits(x, y, token)) {
    throw WorldEditError("moveToken: token " + std::to_string(token) + " cannot go to " +
                         point(x, y) + kTokenSpotTaken);
  }
  takeToken(token);
  putToken(token, x, y);
}

void World::removeToken(int32_t token, int64_t respawnAfter) {
  nextSensePrepared_ = false;
  checkToken(token, "removeToken");
  if (!tokens_.alive[token]) {
    throw WorldEditError("removeToken: token " + std::to_string(token) + " is not on the floor");
  }
  if (respawnAfter < 1 && respawnAfter != -1) {
    throw WorldEditError("removeToken: respawnAfter " + std::to_string(respawnAfter) +
                         ": expected at least 1, or -1 for never");
  }
  takeToken(token);
  // (the respawn phase of this iteration is over: due at t + 1 + d, placed in the respawn
  // phase of t + d, on the floor for the sense of t + 1 + d)
  if (respawnAfter > 0) queueRespawn(token, iteration_ + 1 + respawnAfter);
}

void World::setTokenValue(int type, double value) {
  checkType(type, "setTokenValue");
  if (!std::isfinite(value)) {
    throw WorldEditError("setTokenValue: type " + std::to_string(type) + ": value " +
                         formatNumber(value) + " is not a finite number");
  }
  value_[static_cast<size_t>(type)] = value;
  valueSet_[static_cast<size_t>(type)] = 1;
}

void World::setRespawnDelay(int type, int64_t delay) {
  checkType(type, "setRespawnDelay");
  if (delay < 1 && delay != -1) {
    throw WorldEditError("setRespawnDelay: type " + std::to_string(type) + ": delay " +
                         std::to_string(delay) + ": expected at least 1, or -1 for never");
  }
  respawnDelay_[static_cast<size_t>(type)] = delay;
}

void World::teleportRobot(int robot, float x, float y, float headingDeg) {
  nextSensePrepared_ = false;
  checkRobot(robot, "teleportRobot");
  if (!std::isfinite(headingDeg)) {
    throw WorldEditError("teleportRobot: robot " + std::to_string(robot) + ": heading " +
                         formatNumber(headingDeg) + " is not a finite number");
  }
  if (!robotFits(robot, x, y)) {
    throw WorldEditError("teleportRobot: robot " + std::to_string(robot) + " cannot go to " +
                         point(x, y) +
                         ": outside the arena, on a wall, or over another robot or a token");
  }
  float heading = std::fmod(headingDeg, 360.0f);
  if (heading < 0) heading += 360.0f;
  if (!(heading < 360.0f)) heading = 0.0f;  // (-1e-9 + 360 rounds to 360)
  robots_.x[robot] = x;
  robots_.y[robot] = y;
  robots_.headingDeg[robot] = heading;
  // the robot's disc in the ray grid; its cos and sin again at the next sense; its near list
  // (its anchor now far) and the close pairs (a robot far from its anchor) are made anew
  rayGrid_.moveRobots(robots_.x.data(), robots_.y.data(), params_.robotCount,
                      params_.robotRadius);
  nearCount_[robot] = -1;
  trigCurrent_ = false;
  followCarriers();
}

}  // namespace swarmsim
