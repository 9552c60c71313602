// arena.h — the immutable arena: a wall bitmap from a PNG and what is derived from it once.
//
// Colour convention: a pixel is a wall unless it is white (R, G and B all >= 250); alpha is
// ignored. Pixel (i, j) covers the square [i, i+1) x [j, j+1). Everything outside the image
// counts as wall.
//
// Derived once, at load: the exact Euclidean distance from every point of the half-pixel
// lattice to the nearest wall pixel square, which gives clearance(); per pixel a whole-pixel
// free radius for sphere-traced rays; per block of pixels a lower bound of clearance(). An
// arena of few wall boxes (WallBoxes::usable) gives all of them from its boxes, to the bit;
// only another arena builds the lattice (Felzenszwalb-Huttenlocher, ~50 MB and ~0.15 s for
// 1024 x 1024 px), which the boxes' arena builds only if latticeClearance() asks for it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "spatial/wall_boxes.h"
#include "spatial/wall_index.h"

namespace swarmsim {

class Arena {
 public:
  // loads an environment image (render/png_file.h); throws ConfigError when the file is
  // missing, not a regular file, not a PNG, corrupt, or not WIDTH x HEIGHT ("<file>: image is
  // 800x600 px, expected 1024x1024 ..."), std::bad_alloc when memory runs out
  static Arena load(const std::filesystem::path& image, int width, int height);
  // the same checks without building an arena (for images only drawn, like a background)
  static void checkImage(const std::filesystem::path& image, int width, int height);
  // where the per-pixel steps and the block maps come from: the boxes where they are usable
  // (Auto), or the lattice whatever the arena (for the tests that compare the two)
  enum class FieldSource { Auto, Lattice };
  // from a bitmap (row-major, nonzero = wall), for tests and generated arenas; throws
  // ConfigError when the sizes do not agree
  static Arena fromWalls(int width, int height, std::vector<uint8_t> walls,
                         FieldSource source = FieldSource::Auto);

  int width() const { return width_; }
  int height() const { return height_; }
  bool wall(int x, int y) const {
    return x < 0 || y < 0 || x >= width_ || y >= height_ || walls_[y * width_ + x] != 0;
  }
  const std::vector<uint8_t>& walls() const { return walls_; }
  // distance from point (x, y) to the nearest point of any wall pixel square, within 1 px of
  // the exact value and never more than it (so clearance(p) >= r means a circle of radius r - 1
  // at p touches no wall). 0 inside a wall. Used for collisions and sphere-traced rays.
  // The field from the wall boxes where the arena is few of them, else from the lattice: the
  // same value.
  float clearance(float x, float y) const;
  // the same with the field from the lattice, whatever the arena
  float latticeClearance(float x, float y) const;
  // the walls as boxes (not usable() when there are too many)
  const WallBoxes& wallBoxes() const { return boxes_; }
  // the same boxes by cell, where wallBoxes() is not usable (else not usable itself)
  const WallIndex& wallIndex() const { return index_; }
  // clearance(x, y) >= r, answered from a small per-block map where the whole block is clear
  // enough (the common case, which then leaves the large lattice alone)
  bool clearanceAtLeast(float x, float y, float r) const {
    if (x >= 0 && y >= 0 && x < static_cast<float>(width_) && y < static_cast<float>(height_)) {
      const int block =
          (static_cast<int>(y) >> kBlockShift) * blocksX_ + (static_cast<int>(x) >> kBlockShift);
      if (blockClearance_[block] >= r) return true;
    }
    return clearance(x, y) >= r;
  }

  // per pixel of the image: 0 for a wall pixel, else 1 + a whole number of px s such that the
  // disc of radius s around any point of the pixel square holds no wall (s capped at 254).
  // Row-major, width x height; index y * width + x for 0 <= x < width, 0 <= y < height.
  const uint8_t* stepMap() const { return steps_.data(); }
  // a lower bound of clearance() over the block of kBlockSize px holding (x, y), from the
  // small per-block map alone (0 outside the image)
  float blockClearance(float x, float y) const {
    if (!(x >= 0 && y >= 0 && x < static_cast<float>(width_) && y < static_cast<float>(height_))) {
      return 0;
    }
    return blockClearance_[(static_cast<int>(y) >> kBlockShift) * blocksX_ +
                           (static_cast<int>(x) >> kBlockShift)];
  }
  // blockClearance()'s map itself, per block, row-major with blocksX() per row
  const float* blockClearanceMap() const { return blockClearance_.data(); }
  // the same per block of kBlockSize x kBlockSize pixels: the smallest step of its pixels (so
  // the free radius valid at every point of the block), row-major with blocksX() per row
  static constexpr int kBlockShift = 4;
  static constexpr int kBlockSize = 1 << kBlockShift;
  int blocksX() const { return blocksX_; }
  const uint8_t* blockStepMap() const { return blockSteps_.data(); }

 private:
  void derive(FieldSource source);  // fills the boxes, the steps and the block maps
  // clearance() with the field at the nearest lattice point from the boxes or the lattice
  float clearanceFrom(float x, float y, bool fromBoxes) const;
  // the lattice, built on first use (once, whichever thread asks)
  const float* lattice() const;
  std::vector<float> buildLattice() const;

  int width_ = 0, height_ = 0;
  std::vector<uint8_t> walls_;
  // exact distance from the lattice point (a/2, b/2), 0 <= a <= 2 width, 0 <= b <= 2 height,
  // to the nearest wall pixel square; row-major with (2 width + 1) entries per row. Shared by
  // copies of the arena (the same walls)
  struct Lattice {
    std::once_flag built;
    std::vector<float> field;
  };
  std::shared_ptr<Lattice> lattice_ = std::make_shared<Lattice>();
  std::vector<uint8_t> steps_;
  // per block: the smallest step, and a lower bound of clearance() over the block
  int blocksX_ = 0, blocksY_ = 0;
  std::vector<uint8_t> blockSteps_;
  std::vector<float> blockClearance_;
  WallBoxes boxes_;
  WallIndex index_;
};

}  // namespace swarmsim
