// ground.h — the floor under the robots: an optional image of the arena's size whose colour
// each robot's ground sensor reads under its centre, and a zone id per colour from a palette.
//
// The palette (gGroundPalette) names colours as zones: "RRGGBB=ZONE; RRGGBB=ZONE ...", hex
// colours, zones 0-255, each colour once. With a palette every pixel of the image must be one
// of its colours (exactly: no anti-aliasing), else the image is refused; without one every
// zone reads -1 and only the colour tells. Alpha is ignored. Pixel (i, j) covers
// [i, i+1) x [j, j+1); a point outside the image reads the nearest edge pixel.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "swarmsim/sensors.h"

namespace swarmsim {

// parses a palette; throws std::invalid_argument with what was expected on bad text
std::vector<GroundZone> parseGroundPalette(const std::string& text);
std::string formatGroundPalette(const std::vector<GroundZone>& palette);

class Ground {
 public:
  // loads IMAGE, which must be a WIDTH x HEIGHT PNG whose every pixel is a colour of PALETTE
  // (when not empty); throws ConfigError naming the file, and the first pixel of no zone
  static Ground load(const std::filesystem::path& image, int width, int height,
                     const std::vector<GroundZone>& palette);
  // from pixels (row-major 0xRRGGBB), for tests; the same palette check
  static Ground fromPixels(int width, int height, std::vector<uint32_t> rgb,
                           const std::vector<GroundZone>& palette, const std::string& name);

  int width() const { return width_; }
  int height() const { return height_; }
  // the colour (0xRRGGBB) and zone (-1 without a palette) under (X, Y)
  uint32_t colour(float x, float y) const { return rgb_[index(x, y)]; }
  int32_t zone(float x, float y) const { return zone_[index(x, y)]; }
  const std::vector<uint32_t>& pixels() const { return rgb_; }

 private:
  size_t index(float x, float y) const {
    // (NaN and everything left of or above the image read column or row 0)
    const int i = x >= 1 ? std::min(static_cast<int>(x), width_ - 1) : 0;
    const int j = y >= 1 ? std::min(static_cast<int>(y), height_ - 1) : 0;
    return static_cast<size_t>(j) * static_cast<size_t>(width_) + static_cast<size_t>(i);
  }

  int width_ = 0, height_ = 0;
  std::vector<uint32_t> rgb_;
  std::vector<int32_t> zone_;
};

}  // namespace swarmsim
