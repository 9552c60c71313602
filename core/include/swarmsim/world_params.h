// swarmsim/world_params.h — the immutable description of a world, built once from the Config.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "swarmsim/sensors.h"

namespace swarmsim {

class Config;

struct WorldParams {
  // arena
  int width = 1024;
  int height = 1024;
  std::filesystem::path environmentImage;  // non-white pixels are walls
  std::filesystem::path backgroundImage;   // optional, rendering only ("" = none)
  std::filesystem::path groundImage;       // optional floor for the ground sensor ("" = none)
  std::vector<GroundZone> groundPalette;   // its colours as zones (empty: zones read -1)
  // robots
  int robotCount = 100;
  float robotRadius = 16.0f;
  float maxTranslation = 2.0f;     // px / iteration
  float maxRotationDeg = 30.0f;    // degrees / iteration
  std::vector<RaySpec> rays;       // sensor layout
  float sensorRange = 196.0f;      // px
  // tokens
  int tokenTypes = 2;
  int tokenCount = 0;              // per type
  float tokenRadius = 4.0f;
  int64_t respawnDelay = 500;      // iterations
  double tokenValue = 625.0;       // the positive type's value
  double tokenNegativeValue = -400.0;
  int64_t seasonLength = 0;        // 0 = static
  std::vector<uint8_t> carryable;  // per type (empty: none): carried, never consumed
  // run
  int64_t maxIterations = 1000;
  int64_t logEpoch = 5000;
  uint64_t seed = 0;
  int threads = 1;

  // season k = t / S (0 when static); in season k, type k mod T is positive, others negative.
  int64_t seasonAt(int64_t iteration) const {
    return seasonLength > 0 ? iteration / seasonLength : 0;
  }
  int positiveTypeAt(int64_t iteration) const {
    return static_cast<int>(seasonAt(iteration) % tokenTypes);
  }
  bool carryableType(int type) const {
    return static_cast<size_t>(type) < carryable.size() && carryable[type] != 0;
  }
  double tokenValueAt(int type, int64_t iteration) const {
    return type == positiveTypeAt(iteration) ? tokenValue : tokenNegativeValue;
  }
};

}  // namespace swarmsim
