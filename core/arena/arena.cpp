// arena.cpp — loading the wall bitmap and deriving the distance field from it.
#include "arena/arena.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "image/png_file.h"
#include "swarmsim/config.h"

namespace swarmsim {
namespace {

// a pixel is free space when R, G and B are all at least this
constexpr uint8_t kWhiteLevel = 250;
// half the diagonal of a pixel, rounded up with room for float rounding of the field
constexpr float kHalfDiagonal = 0.708f;
// a pixel centre this far from the walls has the largest step, 255 (254 px free and one
// more px of room for the float rounding of the subtraction)
constexpr float kCapped = 255.0f + kHalfDiagonal;
// clearance() subtracts this so float rounding never lifts it above the exact value
constexpr float kClearanceMargin = 1e-3f;

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// the 1-D squared distance transform of Felzenszwalb & Huttenlocher (2012): out[q] =
// min_p (q - p)^2 + f[p], by the lower envelope of the parabolas rooted at every p. V and Z
// are scratch of n and n + 1 entries.
void distanceTransform1d(const double* f, int n, double* out, int* v, double* z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  // build the envelope: each new parabola hides those whose region it starts before (f is
  // finite, so s > z[0] = -inf always and k never drops below 0)
  for (int q = 1; q < n; ++q) {
    auto meet = [&](int p) {
      return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
    };
    double s = meet(v[k]);
    while (s <= z[k]) s = meet(v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  // read the envelope from left to right
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    out[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

Arena Arena::fromWalls(int width, int height, std::vector<uint8_t> walls, FieldSource source) {
  if (width <= 0 || height <= 0) {
    throw ConfigError("arena: size is " + sizeText(width, height) +
                      " px, expected a positive width and height");
  }
  if (walls.size() != static_cast<size_t>(width) * height) {
    throw ConfigError("arena: bitmap has " + std::to_string(walls.size()) + " pixels, expected " +
                      sizeText(width, height));
  }
  Arena arena;
  arena.width_ = width;
  arena.height_ = height;
  arena.walls_ = std::move(walls);
  arena.derive(source);
  return arena;
}

void Arena::checkImage(const std::filesystem::path& image, int width, int height) {
  readPng(image, width, height, " (gScreenWidth x gScreenHeight)");
}

Arena Arena::load(const std::filesystem::path& image, int width, int height) {
  // wall unless white, row by row as the image is decoded (a 10240 x 10240 px image is 400 MB
  // as RGBA, its wall bitmap 100 MB)
  struct Rows {
    std::vector<uint8_t> walls;
    int width;
  } rows{std::vector<uint8_t>(static_cast<size_t>(width) * height), width};
  const auto toWalls = [](void* context, const uint8_t* rgba, int y) {
    Rows& r = *static_cast<Rows*>(context);
    uint8_t* row = r.walls.data() + static_cast<size_t>(y) * r.width;
    for (int i = 0; i < r.width; ++i) {
      const uint8_t* px = rgba + 4 * i;
      const bool white = px[0] >= kWhiteLevel && px[1] >= kWhiteLevel && px[2] >= kWhiteLevel;
      row[i] = white ? 0 : 1;
    }
  };
  readPngRows(image, width, height, " (gScreenWidth x gScreenHeight)", toWalls, &rows);
  return fromWalls(width, height, std::move(rows.walls));
}

std::vector<float> Arena::buildLattice() const {
  // the half-pixel lattice: point (a, b) is (a/2, b/2) px, 0 <= a <= 2w, 0 <= b <= 2h. The
  // nearest point of a pixel square to a lattice point is itself a lattice point (clamping a
  // multiple of 1/2 to whole bounds), so the distance to the walls is the distance to the
  // nearest lattice point lying in a closed wall square: a site.
  const int nx = 2 * width_ + 1, ny = 2 * height_ + 1;
  auto isSite = [this](int a, int b) {
    // the pixels whose closed square holds (a/2, b/2): one or two per axis
    const int i0 = (a - 1) >> 1, i1 = a >> 1;
    const int j0 = (b - 1) >> 1, j1 = b >> 1;
    return wall(i0, j0) || wall(i1, j0) || wall(i0, j1) || wall(i1, j1);
  };
  // pass 1, down each column: squared distance (lattice units) to the nearest site in it. The
  // image border is all sites (outside is wall), so every column has one.
  std::vector<double> squared(static_cast<size_t>(nx) * ny);
  std::vector<int> lastSite(nx, std::numeric_limits<int>::min() / 2);
  for (int b = 0; b < ny; ++b) {
    for (int a = 0; a < nx; ++a) {
      if (isSite(a, b)) lastSite[a] = b;
      const double gap = b - lastSite[a];
      squared[static_cast<size_t>(b) * nx + a] = gap * gap;
    }
  }
  std::fill(lastSite.begin(), lastSite.end(), std::numeric_limits<int>::max() / 2);
  for (int b = ny - 1; b >= 0; --b) {
    for (int a = 0; a < nx; ++a) {
      double& cell = squared[static_cast<size_t>(b) * nx + a];
      if (cell == 0) lastSite[a] = b;
      const double gap = lastSite[a] - b;
      cell = std::min(cell, gap * gap);
    }
  }
  // pass 2, along each row: the exact 2-D squared distance, then px = sqrt / 2
  std::vector<float> lattice(static_cast<size_t>(nx) * ny, 0.0f);
  std::vector<double> row(nx), out(nx), z(nx + 1);
  std::vector<int> v(nx);
  for (int b = 0; b < ny; ++b) {
    std::copy_n(squared.begin() + static_cast<ptrdiff_t>(b) * nx, nx, row.begin());
    distanceTransform1d(row.data(), nx, out.data(), v.data(), z.data());
    for (int a = 0; a < nx; ++a) {
      lattice[static_cast<size_t>(b) * nx + a] = static_cast<float>(std::sqrt(out[a]) * 0.5);
    }
  }
  return lattice;
}

const float* Arena::lattice() const {
  Lattice& cache = *lattice_;
  std::call_once(cache.built, [&] { cache.field = buildLattice(); });
  return cache.field.data();
}

void Arena::derive(FieldSource source) {
  // the walls as boxes (the bitmap cut once), tested one by one if few, else by cell
  const std::vector<WallBoxes::Box> boxes = WallBoxes::withOutside(walls_, width_, height_);
  boxes_ = WallBoxes(boxes, width_, height_);
  if (!boxes_.usable()) index_ = WallIndex(boxes, width_, height_);
  // the field at a lattice point: from the boxes when they are usable (the lattice's own
  // value, to the bit), else from the lattice, built now
  const bool fromBoxes = source == FieldSource::Auto && boxes_.usable();
  const int nx = 2 * width_ + 1;
  const float* lattice = fromBoxes ? nullptr : this->lattice();
  const auto fieldAt = [&](int a, int b) {
    return fromBoxes ? boxes_.field(a, b) : lattice[static_cast<size_t>(b) * nx + a];
  };
  // per pixel: 0 for walls, else 1 + the free radius valid over the whole pixel square;
  // per block (the last ones may be cut by the image edge) the smallest of its pixels'
  steps_.assign(walls_.size(), 0);
  blocksX_ = (width_ + kBlockSize - 1) >> kBlockShift;
  blocksY_ = (height_ + kBlockSize - 1) >> kBlockShift;
  blockSteps_.assign(static_cast<size_t>(blocksX_) * blocksY_, 255);
  blockClearance_.assign(blockSteps_.size(), std::numeric_limits<float>::infinity());
  for (int by = 0; by < blocksY_; ++by) {
    for (int bx = 0; bx < blocksX_; ++bx) {
      const int i0 = bx << kBlockShift, i1 = std::min(width_, i0 + kBlockSize);
      const int j0 = by << kBlockShift, j1 = std::min(height_, j0 + kBlockSize);
      uint8_t& block = blockSteps_[static_cast<size_t>(by) * blocksX_ + bx];
      // a block whose every pixel centre is at least kCapped from the walls (so no wall pixel
      // in it) has every pixel at the cap: a float field of kCapped less kHalfDiagonal floors
      // to 254 or more (most of a large arena; the boxes' least field over the block's lattice
      // range is at most that of its centres)
      const bool capped =
          fromBoxes && boxes_.leastField(2 * i0 + 1, 2 * i1 - 1, 2 * j0 + 1, 2 * j1 - 1) >= kCapped;
      if (capped) {
        for (int j = j0; j < j1; ++j) {
          std::fill_n(steps_.begin() + static_cast<ptrdiff_t>(j) * width_ + i0, i1 - i0, 255);
        }
        continue;
      }
      for (int j = j0; j < j1; ++j) {
        for (int i = i0; i < i1; ++i) {
          const size_t p = static_cast<size_t>(j) * width_ + i;
          if (walls_[p] != 0) {
            block = 0;
            continue;
          }
          const float centre = fieldAt(2 * i + 1, 2 * j + 1);
          const float radius = std::clamp(std::floor(centre - kHalfDiagonal), 0.0f, 254.0f);
          steps_[p] = static_cast<uint8_t>(1 + static_cast<int>(radius));
          block = std::min(block, steps_[p]);
        }
      }
    }
  }
  // clearance() at a point of a block reads a lattice point a = round(2x), b = round(2y) of
  // the block's closed lattice range and subtracts at most sqrt(2)/4 px (bounded here by
  // 0.36) and the margin; a block holding a wall pixel has 0
  for (int by = 0; by < blocksY_; ++by) {
    for (int bx = 0; bx < blocksX_; ++bx) {
      const int a0 = 2 * (bx << kBlockShift), a1 = std::min(2 * width_, a0 + 2 * kBlockSize);
      const int b0 = 2 * (by << kBlockShift), b1 = std::min(2 * height_, b0 + 2 * kBlockSize);
      float least = std::numeric_limits<float>::infinity();
      if (fromBoxes) {
        least = boxes_.leastField(a0, a1, b0, b1);
      } else {
        for (int b = b0; b <= b1; ++b)
          for (int a = a0; a <= a1; ++a) least = std::min(least, fieldAt(a, b));
      }
      const bool walled = blockSteps_[by * blocksX_ + bx] == 0;
      blockClearance_[by * blocksX_ + bx] =
          walled ? 0.0f : std::max(0.0f, least - 0.36f - 2 * kClearanceMargin);
    }
  }
}

float Arena::clearance(float x, float y) const {
  return clearanceFrom(x, y, boxes_.usable());
}

float Arena::latticeClearance(float x, float y) const {
  return clearanceFrom(x, y, false);
}

float Arena::clearanceFrom(float x, float y, bool fromBoxes) const {
  // outside the image (or NaN): 0
  if (!(x >= 0 && y >= 0 && x < static_cast<float>(width_) && y < static_cast<float>(height_))) {
    return 0;
  }
  // the nearest lattice point q is within sqrt(2)/4 px; the field is 1-Lipschitz, so
  // field(q) - |p - q| is a lower bound at most 2 |p - q| < 0.71 px below the exact value.
  // (Inside a wall pixel q lies on that pixel's closed square, where the field is 0: so 0.)
  const int a = static_cast<int>(2 * x + 0.5f), b = static_cast<int>(2 * y + 0.5f);
  const float qx = 0.5f * static_cast<float>(a), qy = 0.5f * static_cast<float>(b);
  const float offset = std::sqrt((x - qx) * (x - qx) + (y - qy) * (y - qy));
  const float field =
      fromBoxes ? boxes_.field(a, b) : lattice()[static_cast<size_t>(b) * (2 * width_ + 1) + a];
  return std::max(0.0f, field - offset - kClearanceMargin);
}

}  // namespace swarmsim
