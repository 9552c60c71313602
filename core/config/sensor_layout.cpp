// sensor_layout.cpp — the ray layout as text: "forward,lateral,angle" triples separated by ';'.
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/text.h"
#include "config/value_text.h"
#include "swarmsim/sensors.h"

namespace swarmsim {

namespace {
constexpr const char* kRayFormat = "'forward,lateral,angle' (px, px, degrees)";

// one number of a ray, as a finite float
float parseRayNumber(std::string_view text, size_t ray) {
  const std::optional<double> value = value_text::parseReal(config_text::trim(text));
  if (!value || std::fabs(*value) > std::numeric_limits<float>::max()) {
    throw std::invalid_argument("sensor layout: ray " + std::to_string(ray) + ": '" +
                                std::string(config_text::trim(text)) +
                                "' is not a number; expected " + kRayFormat);
  }
  return static_cast<float>(*value);
}

// one "forward,lateral,angle" item
RaySpec parseRay(std::string_view item, size_t ray) {
  std::array<std::string_view, 3> parts;
  size_t count = 0;
  size_t start = 0;
  while (true) {
    const size_t comma = item.find(',', start);
    const std::string_view part = item.substr(start, comma - start);
    if (count < parts.size()) parts[count] = part;
    ++count;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (count != 3) {
    throw std::invalid_argument("sensor layout: ray " + std::to_string(ray) + " has " +
                                std::to_string(count) + " numbers; expected " + kRayFormat);
  }
  return RaySpec{parseRayNumber(parts[0], ray), parseRayNumber(parts[1], ray),
                 parseRayNumber(parts[2], ray)};
}

// the shortest text that reads back to the same float
std::string formatFloat(float value) {
  if (value == 0) return "0";  // also -0
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}
}  // namespace

std::vector<RaySpec> parseSensorLayout(const std::string& text) {
  if (config_text::trim(text).empty()) {
    throw std::invalid_argument(std::string("sensor layout is empty; expected ") + kRayFormat +
                                " triples separated by ';'");
  }
  // rays are numbered from 1 in messages; an empty item (";;" or a trailing ';') is an error
  std::vector<RaySpec> rays;
  const std::string_view all(text);
  size_t start = 0;
  while (true) {
    const size_t semicolon = all.find(';', start);
    const std::string_view item = all.substr(start, semicolon - start);
    const size_t ray = rays.size() + 1;
    if (config_text::trim(item).empty()) {
      throw std::invalid_argument("sensor layout: ray " + std::to_string(ray) +
                                  " is empty; expected " + kRayFormat);
    }
    rays.push_back(parseRay(item, ray));
    if (semicolon == std::string_view::npos) break;
    start = semicolon + 1;
  }
  return rays;
}

std::string formatSensorLayout(const std::vector<RaySpec>& rays) {
  std::string text;
  for (size_t i = 0; i < rays.size(); ++i) {
    if (i) text += "; ";
    text += formatFloat(rays[i].forward) + "," + formatFloat(rays[i].lateral) + "," +
            formatFloat(rays[i].angleDeg);
  }
  return text;
}

const char* hitKindName(HitKind k) {
  switch (k) {
    case HitKind::Nothing:
      return "nothing";
    case HitKind::Wall:
      return "wall";
    case HitKind::Robot:
      return "robot";
    case HitKind::Token:
      return "token";
  }
  return "unknown";
}

}  // namespace swarmsim
