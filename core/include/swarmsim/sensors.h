// swarmsim/sensors.h — ray sensor layout and readings.
//
// Coordinates are image pixels: x to the right, y down, angles in degrees. A robot with
// heading h faces direction (cos h, sin h); an angle a relative to the robot means direction
// h + a. A ray's origin is given in the robot frame: `forward` along the heading, `lateral`
// along h + 90 degrees. A ray ignores its own robot's body.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmsim {

struct RaySpec {
  float forward = 0;   // px along the heading from the robot centre
  float lateral = 0;   // px along heading + 90 degrees
  float angleDeg = 0;  // direction relative to the heading
};

// MODEL.md §3.3: two parallel rays forward (origins +-8 px to the side), two backward, and one at
// each of -90, -45, +45, +90 degrees. Format: "forward,lateral,angle" separated by ';'.
inline constexpr const char* kDefaultSensorLayout =
    "0,-8,0; 0,8,0; 0,-8,180; 0,8,180; 0,0,-90; 0,0,-45; 0,0,45; 0,0,90";

// parses a layout; throws std::invalid_argument with what was expected on bad text.
std::vector<RaySpec> parseSensorLayout(const std::string& text);
std::string formatSensorLayout(const std::vector<RaySpec>& rays);

enum class HitKind : uint8_t { Nothing = 0, Wall = 1, Robot = 2, Token = 3 };
const char* hitKindName(HitKind k);

// one ray's reading (16 bytes: the kind is padded to four)
struct RayHit {
  float distance = 0;  // px from the ray origin to the first hit; the range when nothing
  HitKind kind = HitKind::Nothing;
  int32_t type = -1;   // token type for Token, else -1
  int32_t index = -1;  // robot index for Robot, token index for Token, else -1
};
static_assert(sizeof(RayHit) == 16, "RayHit's size is documented above");

// a colour of the floor image named as a zone (gGroundPalette)
struct GroundZone {
  uint32_t rgb = 0;  // 0xRRGGBB
  int32_t zone = 0;  // 0-255
};

// what a controller sees each step: its own readings only
struct RobotSensors {
  const RayHit* rays = nullptr;
  int count = 0;
  float range = 0;  // sensor range in px (proximity = distance / range)
  const RayHit& operator[](int i) const { return rays[i]; }
  // the ground sensor: the floor image's colour under the robot's centre (0xRRGGBB; white
  // without gGroundImageFilename) and its zone in gGroundPalette (-1 without a palette)
  uint32_t groundColour = 0xFFFFFF;
  int32_t groundZone = -1;
  // the carryable token the robot holds (-1 none)
  int32_t carrying = -1;
};

}  // namespace swarmsim
