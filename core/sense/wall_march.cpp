// wall_march.cpp — the first wall along a ray by marching the wall bitmap: sphere steps on the
// arena's free-radius maps far from walls, exact pixel steps near them.
#include "sense/ray_caster.h"

#include <limits>

#include "spatial/wall_boxes.h"

namespace swarmsim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// sphere steps shorter than this many px are replaced by exact pixel steps
constexpr int kShortestSphereStep = 2;
// block steps up to this many px are replaced by the pixel's own step
constexpr int kSmallestBlockStep = 8;

}  // namespace

float RayCaster::marchWalls(float ox, float oy, float dx, float dy, float limit) const {
  const uint8_t* steps = arena_.stepMap();
  const uint8_t* blocks = arena_.blockStepMap();
  const int blocksX = arena_.blocksX();
  const int width = arena_.width(), height = arena_.height();
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  float t = 0;
  float px = ox, py = oy;
  for (;;) {
    // the pixel holding the current point: outside the image is wall
    if (!(px >= 0 && py >= 0 && px < w && py < h)) return t;
    int ix = static_cast<int>(px), iy = static_cast<int>(py);
    // far from walls the block's step will do, from a map small enough to stay in cache;
    // nearer, the pixel's own
    int step = blocks[(iy >> Arena::kBlockShift) * blocksX + (ix >> Arena::kBlockShift)];
    if (step <= kSmallestBlockStep) step = steps[iy * width + ix];
    if (step == 0) return t;
    if (step <= kShortestSphereStep) {
      // near a wall: exact pixel steps, each crossing computed from the origin (so the answer
      // does not depend on where the sphere steps ended)
      // (the signs as arithmetic, the zero cases as selects: coin flips to a predictor)
      const int ex = static_cast<int>(dx > 0), ey = static_cast<int>(dy > 0);
      const int sx = 2 * ex - 1, sy = 2 * ey - 1;
      // (WallBoxes::crossing, the boxes' own crossings: the same distance to the bit)
      const float perX = 1.0f / dx, perY = 1.0f / dy;
      const float firstX = WallBoxes::crossing(static_cast<float>(ix + ex), ox, perX);
      const float firstY = WallBoxes::crossing(static_cast<float>(iy + ey), oy, perY);
      float nextX = dx == 0 ? kInf : firstX;
      float nextY = dy == 0 ? kInf : firstY;
      do {
        if (nextX <= nextY) {
          t = nextX;
          ix += sx;
          nextX = WallBoxes::crossing(static_cast<float>(ix + ex), ox, perX);
        } else {
          t = nextY;
          iy += sy;
          nextY = WallBoxes::crossing(static_cast<float>(iy + ey), oy, perY);
        }
        if (t > limit) return -1;
        if (ix < 0 || iy < 0 || ix >= width || iy >= height) return t;
        step = steps[iy * width + ix];
        if (step == 0) return t;
      } while (step <= kShortestSphereStep);
    }
    // far from walls: no wall square within step - 1 px of any point of this pixel
    t += static_cast<float>(step - 1);
    if (t > limit) return -1;
    px = ox + t * dx;
    py = oy + t * dy;
  }
}

}  // namespace swarmsim
