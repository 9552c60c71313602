// core_keys.cpp — every key the engine reads, declared once, with its default and doc.
#include "sim/core_keys.h"

#include <algorithm>
#include <stdexcept>

#include "arena/ground.h"

namespace swarmsim {

namespace {

constexpr double kMaxInt = 9007199254740991.0;  // 2^53 - 1: every Int key is exact as a double

std::string checkPalette(const std::string& text) {
  try {
    parseGroundPalette(text);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

// "0, 2": token types, each once (checked against gTokenTypes by worldParamsFrom)
std::vector<int> parseTypeList(const std::string& text) {
  std::vector<int> types;
  size_t from = 0;
  while (from < text.size()) {
    const size_t end = std::min(text.find(',', from), text.size());
    const std::string item = text.substr(from, end - from);
    const size_t b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    const std::string digits = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (digits.empty() || digits.size() > 2 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      throw std::invalid_argument("'" + item + "': expected token types 0-63 separated by ','");
    }
    const int type = std::stoi(digits);
    if (std::find(types.begin(), types.end(), type) != types.end()) {
      throw std::invalid_argument("type " + digits + " listed twice");
    }
    types.push_back(type);
    from = end + 1;
    if (end < text.size() && from == text.size()) {
      throw std::invalid_argument("a ',' at the end; expected token types separated by ','");
    }
  }
  return types;
}

std::string checkTypeList(const std::string& text) {
  try {
    parseTypeList(text);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::string checkLayout(const std::string& text) {
  try {
    parseSensorLayout(text);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

}  // namespace

std::vector<KeyDecl> coreKeys() {
  return {
      // the experiment
      stringKey("gController", std::nullopt, "the controller plugin (see --list-plugins)"),
      intKey("gMaxIt", 1000, 1, kMaxInt, "iterations to run"),
      intKey("gRandomSeed", -1, -1, kMaxInt,
             "master random seed; -1 draws one at start and records it in config.properties"),
      intKey("gThreads", 1, 1, 256,
             "threads for the sense and control phases, and a large swarm's moves and token "
             "claims (results do not depend on it; a step runs on one where trials find that "
             "faster: run.json's steps_on_all_threads)"),
      intKey("gLogEpoch", 5000, 1, kMaxInt, "iterations per logging epoch (observers' onEpoch)"),
      // the arena
      intKey("gScreenWidth", 1024, 16, 16384, "arena width in px (the images must match)"),
      intKey("gScreenHeight", 1024, 16, 16384, "arena height in px (the images must match)"),
      pathKey("gEnvironmentImageFilename", std::nullopt,
              "PNG of walls and obstacles: every non-white pixel is a wall"),
      pathKey("gBackgroundImageFilename", "",
              "optional PNG drawn under everything in snapshots (no value: plain white)"),
      pathKey("gGroundImageFilename", "",
              "optional PNG of the floor (the arena's size): each robot's ground sensor reads "
              "the colour under its centre; drawn under everything in snapshots"),
      stringKey("gGroundPalette", "",
                "the floor's colours as zones, 'RRGGBB=ZONE' (hex, zone 0-255) separated by "
                "';'; every pixel of gGroundImageFilename must then be one of them (no value: "
                "zones read -1)",
                &checkPalette),
      // the robots
      intKey("gInitialNumberOfRobots", 100, 1, 100000, "robots in the arena"),
      realKey("gRobotDiameter", 32, 1, 512, "robot body diameter in px"),
      realKey("gMaxTranslationalSpeed", 2, 0, 1000, "maximum translational speed, px/iteration"),
      realKey("gMaxRotationalSpeed", 30, 0, 180, "maximum rotational speed, degrees/iteration"),
      realKey("gSensorRange", 196, 1, 16384, "ray sensor range in px"),
      stringKey("gSensorLayout", std::string(kDefaultSensorLayout),
                "rays as 'forward,lateral,angle' triples separated by ';' (px, px, degrees)",
                &checkLayout),
      // the tokens
      intKey("gTokenTypes", 2, 1, 64, "number of token types (colours)"),
      intKey("gTokenCount", 300, 0, 1000000, "tokens per type"),
      realKey("gTokenRadius", 4, 0.5, 256, "token radius in px"),
      intKey("gTokenRespawnDelay", 500, 1, kMaxInt,
             "iterations before a consumed token reappears at a new random free place: consumed "
             "at t, it can be seen and consumed again from t + this (1: the next iteration)"),
      realKey("gTokenValue", 625, -1e12, 1e12, "energy value of the positive token type"),
      realKey("gTokenNegativeValue", -400, -1e12, 1e12, "energy value of every other type"),
      intKey("gSeasonLength", 0, 0, kMaxInt,
             "iterations per season (0 = static); in season k type k mod gTokenTypes is positive"),
      stringKey("gCarriedTokenTypes", "",
                "token types robots carry instead of consuming, as '0, 2' (no value: none): a "
                "robot picks one up and drops it when its controller asks (Actuators::grip)",
                &checkTypeList),
      // snapshots
      boolKey("gSnapshots", false, "write PNG snapshots into snapshots/"),
      intKey("gSnapshotsFrequency", 1000, 1, kMaxInt,
             "a snapshot every N iterations, plus the first and the last"),
      boolKey("gSnapshotRays", false, "draw the sensor rays in snapshots"),
  };
}

WorldParams worldParamsFrom(const Config& c) {
  WorldParams p;
  p.width = static_cast<int>(c.getInt("gScreenWidth"));
  p.height = static_cast<int>(c.getInt("gScreenHeight"));
  p.environmentImage = c.getPath("gEnvironmentImageFilename");
  p.backgroundImage = c.getPath("gBackgroundImageFilename");
  p.groundImage = c.getPath("gGroundImageFilename");
  p.groundPalette = parseGroundPalette(c.getString("gGroundPalette"));
  if (!p.groundPalette.empty() && p.groundImage.empty()) {
    throw ConfigError(c.where("gGroundPalette").str() +
                      ": key 'gGroundPalette': a palette without a floor image; set "
                      "gGroundImageFilename or leave gGroundPalette empty");
  }
  p.robotCount = static_cast<int>(c.getInt("gInitialNumberOfRobots"));
  p.robotRadius = static_cast<float>(c.getReal("gRobotDiameter") / 2);
  p.maxTranslation = static_cast<float>(c.getReal("gMaxTranslationalSpeed"));
  p.maxRotationDeg = static_cast<float>(c.getReal("gMaxRotationalSpeed"));
  p.rays = parseSensorLayout(c.getString("gSensorLayout"));
  p.sensorRange = static_cast<float>(c.getReal("gSensorRange"));
  p.tokenTypes = static_cast<int>(c.getInt("gTokenTypes"));
  p.tokenCount = static_cast<int>(c.getInt("gTokenCount"));
  p.tokenRadius = static_cast<float>(c.getReal("gTokenRadius"));
  p.respawnDelay = c.getInt("gTokenRespawnDelay");
  p.tokenValue = c.getReal("gTokenValue");
  p.tokenNegativeValue = c.getReal("gTokenNegativeValue");
  p.seasonLength = c.getInt("gSeasonLength");
  for (const int type : parseTypeList(c.getString("gCarriedTokenTypes"))) {
    if (type >= p.tokenTypes) {
      throw ConfigError(c.where("gCarriedTokenTypes").str() + ": key 'gCarriedTokenTypes': type " +
                        std::to_string(type) + " does not exist: types are 0-" +
                        std::to_string(p.tokenTypes - 1) + " (gTokenTypes set at " +
                        c.where("gTokenTypes").str() + ")");
    }
    p.carryable.resize(static_cast<size_t>(p.tokenTypes), 0);
    p.carryable[static_cast<size_t>(type)] = 1;
  }
  p.maxIterations = c.getInt("gMaxIt");
  p.logEpoch = c.getInt("gLogEpoch");
  const int64_t seed = c.getInt("gRandomSeed");
  p.seed = seed < 0 ? 0 : static_cast<uint64_t>(seed);
  p.threads = static_cast<int>(c.getInt("gThreads"));
  // cross-key checks: the robot must fit inside the arena
  if (2 * p.robotRadius >= static_cast<float>(std::min(p.width, p.height))) {
    throw ConfigError(c.where("gRobotDiameter").str() + ": key 'gRobotDiameter': value '" +
                      c.text("gRobotDiameter") + "' does not fit in a " + std::to_string(p.width) +
                      "x" + std::to_string(p.height) + " arena (gScreenWidth set at " +
                      c.where("gScreenWidth").str() + ", gScreenHeight at " +
                      c.where("gScreenHeight").str() + ")");
  }
  return p;
}

}  // namespace swarmsim
