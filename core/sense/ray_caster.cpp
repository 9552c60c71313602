// ray_caster.cpp — the fast ray caster: grid walks for circles, sphere tracing for walls.
#include "sense/ray_caster.h"

#include "sense/nearest_hit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmsim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// sphere steps shorter than this many px are replaced by exact pixel steps
constexpr int kShortestSphereStep = 2;
// block steps up to this many px are replaced by the pixel's own step
constexpr int kSmallestBlockStep = 8;

using Nearest = NearestHit<float>;

// one ray against discs of one radius
struct DiscTest {
  float ox, oy, dx, dy;
  float radius, radius2;
  int rank;
  // offers the disc centred at (cx, cy) with id I to BEST when the ray hits it before BEST
  void operator()(float cx, float cy, int32_t i, Nearest& best) const {
    const float fx = cx - ox, fy = cy - oy;
    // the squared half-chord from the cross product, which keeps its precision at grazing
    const float across = fx * dy - fy * dx;
    const float disc = radius2 - across * across;
    const float outside = fx * fx + fy * fy - radius2;
    // the line misses the disc and the origin is outside it (most discs of a cell)
    if (disc < 0 && outside > 0) return;
    const float along = fx * dx + fy * dy;
    // entirely behind the origin, or cannot come before the nearest hit
    if (along + radius < 0 || along - radius > best.t) return;
    float t = 0;
    if (outside > 0) {
      if (along <= 0) return;
      t = outside / (along + std::sqrt(disc));  // along - sqrt(disc) without cancellation
    }
    best.offer(t, rank, i);
  }
};

// walks the cells the ray passes through, in order (Amanatides-Woo), testing the discs stored
// in each; a disc is stored in every cell it overlaps, so the cell holding a hit point holds
// the disc, and the walk ends in the first cell whose exit lies beyond the nearest hit
void walkCells(const CircleGrid& tokens, const CircleGrid& robots, const DiscTest& tokenTest,
               const DiscTest& robotTest, int ignoreRobot, Nearest& best) {
  const float ox = tokenTest.ox, oy = tokenTest.oy, dx = tokenTest.dx, dy = tokenTest.dy;
  const float cell = tokens.cellSize();
  const int nx = tokens.nx(), ny = tokens.ny();
  int cx = tokens.cellX(ox), cy = tokens.cellY(oy);
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  float nextX = dx == 0 ? kInf : (static_cast<float>(cx + (dx > 0)) * cell - ox) / dx;
  float nextY = dy == 0 ? kInf : (static_cast<float>(cy + (dy > 0)) * cell - oy) / dy;
  const float stepX = dx == 0 ? kInf : cell / std::abs(dx);
  const float stepY = dy == 0 ? kInf : cell / std::abs(dy);
  for (;;) {
    // the discs of this cell
    const int c = cy * nx + cx;
    for (const CircleGrid::Entry& e : tokens.cellAt(c)) tokenTest(e.x, e.y, e.id, best);
    for (const CircleGrid::Entry& e : robots.cellAt(c)) {
      if (e.id != ignoreRobot) robotTest(e.x, e.y, e.id, best);
    }
    // a hit no further than this cell's exit cannot be beaten by a later cell
    const float exit = std::min(nextX, nextY);
    if (best.t <= exit) return;
    // the next cell, chosen without a branch (the choice is a coin flip to the predictor)
    const bool alongX = nextX < nextY;
    cx += alongX ? sx : 0;
    cy += alongX ? 0 : sy;
    nextX += alongX ? stepX : 0.0f;
    nextY += alongX ? 0.0f : stepY;
    if (static_cast<unsigned>(cx) >= static_cast<unsigned>(nx) ||
        static_cast<unsigned>(cy) >= static_cast<unsigned>(ny)) {
      return;
    }
  }
}

}  // namespace

RayCaster::RayCaster(const Arena& arena, float maxRange) : arena_(arena), maxRange_(maxRange) {}

float RayCaster::castWalls(float ox, float oy, float dx, float dy, float limit) const {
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
      const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
      const int ex = dx > 0 ? 1 : 0, ey = dy > 0 ? 1 : 0;
      float nextX = dx == 0 ? kInf : (static_cast<float>(ix + ex) - ox) / dx;
      float nextY = dy == 0 ? kInf : (static_cast<float>(iy + ey) - oy) / dy;
      do {
        if (nextX <= nextY) {
          t = nextX;
          ix += sx;
          nextX = (static_cast<float>(ix + ex) - ox) / dx;
        } else {
          t = nextY;
          iy += sy;
          nextY = (static_cast<float>(iy + ey) - oy) / dy;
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

RayHit RayCaster::cast(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
                       int ignoreRobot) const {
  Nearest best{range};
  const float rt = scene.tokenRadius, rr = scene.robotRadius;
  const DiscTest tokens{ox, oy, dx, dy, rt, rt * rt, 2};
  const DiscTest robots{ox, oy, dx, dy, rr, rr * rr, 1};
  if (scene.tokenCells != nullptr && scene.robotCells != nullptr) {
    // the cells along the ray, nearest first (on a local copy of the nearest hit, which the
    // compiler then keeps in registers: it cannot alias the grids)
    Nearest nearest = best;
    walkCells(*scene.tokenCells, *scene.robotCells, tokens, robots, ignoreRobot, nearest);
    best = nearest;
  } else {
    // no grids: every live token and every other robot
    for (int i = 0; i < scene.tokenCount; ++i) {
      if (scene.tokenAlive == nullptr || scene.tokenAlive[i]) {
        tokens(scene.tokenX[i], scene.tokenY[i], i, best);
      }
    }
    for (int i = 0; i < scene.robotCount; ++i) {
      if (i != ignoreRobot) robots(scene.robotX[i], scene.robotY[i], i, best);
    }
  }
  // walls win ties
  const float wallT = castWalls(ox, oy, dx, dy, best.t);
  if (wallT >= 0) best = Nearest{wallT, 0, -1};
  // the reading
  RayHit hit;
  hit.distance = best.t;
  if (best.rank == 0) {
    hit.kind = HitKind::Wall;
  } else if (best.rank == 1) {
    hit.kind = HitKind::Robot;
    hit.index = best.index;
  } else if (best.rank == 2) {
    hit.kind = HitKind::Token;
    hit.index = best.index;
    hit.type = scene.tokenType[best.index];
  } else {
    hit.distance = range;
  }
  return hit;
}

}  // namespace swarmsim
