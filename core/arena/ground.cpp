// ground.cpp — the floor image and its palette of zones.
#include "arena/ground.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "image/png_file.h"
#include "swarmsim/config.h"

namespace swarmsim {

namespace {

std::string hex(uint32_t rgb) {
  char text[8];
  std::snprintf(text, sizeof text, "%06x", static_cast<unsigned>(rgb & 0xFFFFFFu));
  return text;
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

std::vector<GroundZone> parseGroundPalette(const std::string& text) {
  std::vector<GroundZone> palette;
  size_t from = 0;
  while (from <= text.size()) {
    const size_t end = std::min(text.find(';', from), text.size());
    const std::string entry = trimmed(text.substr(from, end - from));
    from = end + 1;
    if (entry.empty()) {
      if (end == text.size()) break;
      throw std::invalid_argument("an empty entry; expected RRGGBB=ZONE entries separated by ';'");
    }
    const size_t eq = entry.find('=');
    const std::string colour = trimmed(entry.substr(0, eq));
    const std::string zone = eq == std::string::npos ? "" : trimmed(entry.substr(eq + 1));
    const bool hexColour = colour.size() == 6 && colour.find_first_not_of(
                                                     "0123456789abcdefABCDEF") == std::string::npos;
    const bool digits = !zone.empty() && zone.size() <= 3 &&
                        zone.find_first_not_of("0123456789") == std::string::npos;
    if (eq == std::string::npos || !hexColour || !digits || std::stoi(zone) > 255) {
      throw std::invalid_argument("entry '" + entry +
                                  "': expected RRGGBB=ZONE, a hex colour and a zone 0-255");
    }
    const GroundZone z{static_cast<uint32_t>(std::stoul(colour, nullptr, 16)), std::stoi(zone)};
    for (const GroundZone& seen : palette) {
      if (seen.rgb == z.rgb) throw std::invalid_argument("colour " + colour + " named twice");
    }
    palette.push_back(z);
  }
  return palette;
}

std::string formatGroundPalette(const std::vector<GroundZone>& palette) {
  std::string text;
  for (const GroundZone& z : palette) {
    text += (text.empty() ? "" : "; ") + hex(z.rgb) + "=" + std::to_string(z.zone);
  }
  return text;
}

Ground Ground::fromPixels(int width, int height, std::vector<uint32_t> rgb,
                          const std::vector<GroundZone>& palette, const std::string& name) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height) {
    throw ConfigError(name + ": " + std::to_string(rgb.size()) + " pixels for a " +
                      std::to_string(width) + "x" + std::to_string(height) + " ground");
  }
  Ground g;
  g.width_ = width;
  g.height_ = height;
  g.zone_.assign(rgb.size(), -1);
  // every pixel's zone from the palette (a colour of none: the image is refused)
  if (!palette.empty()) {
    for (size_t i = 0; i < rgb.size(); ++i) {
      const auto z = std::find_if(palette.begin(), palette.end(),
                                  [&](const GroundZone& p) { return p.rgb == rgb[i]; });
      if (z == palette.end()) {
        const size_t w = static_cast<size_t>(width);
        throw ConfigError(name + ": pixel (" + std::to_string(i % w) + ", " +
                          std::to_string(i / w) + ") is " + hex(rgb[i]) +
                          ", a colour of no zone of gGroundPalette (" +
                          formatGroundPalette(palette) + ")");
      }
      g.zone_[i] = z->zone;
    }
  }
  g.rgb_ = std::move(rgb);
  return g;
}

Ground Ground::load(const std::filesystem::path& image, int width, int height,
                    const std::vector<GroundZone>& palette) {
  const RgbaImage decoded = readPng(image, width, height, " (gScreenWidth x gScreenHeight)");
  std::vector<uint32_t> rgb(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < rgb.size(); ++i) {
    const uint8_t* px = decoded.rgba.data() + 4 * i;
    rgb[i] = static_cast<uint32_t>(px[0]) << 16 | static_cast<uint32_t>(px[1]) << 8 | px[2];
  }
  return fromPixels(width, height, std::move(rgb), palette, image.string());
}

}  // namespace swarmsim
