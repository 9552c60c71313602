// arena.h — the immutable arena: a wall bitmap from a PNG and what is derived from it once.
//
// Colour convention: a pixel is a wall unless it is white (R, G and B all >= 250); alpha is
// ignored. Pixel (i, j) covers the square [i, i+1) x [j, j+1). Everything outside the image
// counts as wall.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace swarmsim {

class Arena {
 public:
  // loads an environment image with SDL2_image; throws ConfigError when the file is missing,
  // unreadable, or not WIDTH x HEIGHT ("<file>: image is 800x600, expected 1024x1024 ...")
  static Arena load(const std::filesystem::path& image, int width, int height);
  // from a bitmap (row-major, nonzero = wall), for tests and generated arenas
  static Arena fromWalls(int width, int height, std::vector<uint8_t> walls);

  int width() const { return width_; }
  int height() const { return height_; }
  bool wall(int x, int y) const {
    return x < 0 || y < 0 || x >= width_ || y >= height_ || walls_[y * width_ + x] != 0;
  }
  const std::vector<uint8_t>& walls() const { return walls_; }
  // distance from point (x, y) to the nearest point of any wall pixel square, within 1 px of
  // the exact value and never more than it (so clearance(p) >= r means a circle of radius r - 1
  // at p touches no wall). 0 inside a wall. Used for collisions and sphere-traced rays.
  float clearance(float x, float y) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> walls_;
  std::vector<float> distance_;  // per pixel: distance from the pixel centre to the nearest wall
};

}  // namespace swarmsim
