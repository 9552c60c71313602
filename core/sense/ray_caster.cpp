// ray_caster.cpp — the fast ray caster: grid walks for circles, sphere tracing for walls.
#include "sense/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarmsim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
// sphere steps shorter than this many px are replaced by exact pixel steps
constexpr int kShortestSphereStep = 2;

// the nearest hit so far; rank orders ties: wall 0, robot 1, token 2, nothing 3
struct Nearest {
  float t;
  int rank = 3;
  int32_t index = -1;
  void offer(float at, int kindRank, int32_t i) {
    if (at < t || (at == t && (kindRank < rank || (kindRank == rank && i < index)))) {
      t = at;
      rank = kindRank;
      index = i;
    }
  }
};

// one ray and the circles of one kind it is tested against
struct DiscTest {
  float ox, oy, dx, dy;
  float radius, radius2;
  const float* x;
  const float* y;
  int rank;
  // offers the disc of item I to BEST when the ray hits it before BEST
  void operator()(int32_t i, Nearest& best) const {
    const float fx = x[i] - ox, fy = y[i] - oy;
    const float along = fx * dx + fy * dy;
    // entirely behind the origin, or cannot come before the nearest hit
    if (along + radius < 0 || along - radius > best.t) return;
    const float outside = fx * fx + fy * fy - radius2;
    float t = 0;
    if (outside > 0) {
      // the squared half-chord from the cross product, which keeps its precision at grazing
      const float across = fx * dy - fy * dx;
      const float disc = radius2 - across * across;
      if (along <= 0 || disc < 0) return;
      t = outside / (along + std::sqrt(disc));  // along - sqrt(disc) without cancellation
    }
    best.offer(t, rank, i);
  }
};

// visits the grid cells that can hold the centre of a circle of radius TEST.radius touching
// the ray from t = 0 to t = best.t, one column across the ray's major axis at a time in the
// direction of travel, and stops once no circle centred beyond the next column boundary could
// be hit before best.t (which shrinks as hits are found).
template <bool kYMajor, class Skip>
void walkGrid(const UniformGrid& grid, const DiscTest& test, Nearest& best, Skip&& skip) {
  // coordinates along the major axis (u) and across it (v)
  const float ou = kYMajor ? test.oy : test.ox, ov = kYMajor ? test.ox : test.oy;
  const float du = kYMajor ? test.dy : test.dx, dv = kYMajor ? test.dx : test.dy;
  const int nu = kYMajor ? grid.ny() : grid.nx();
  const float cell = grid.cellSize(), r = test.radius;
  const int su = du > 0 ? 1 : -1;
  const float slope = dv / du;         // |slope| <= 1 on the major axis
  const float band = r / std::abs(du);  // half-width across of centres within r of the line
  auto cellU = [&](float u) { return kYMajor ? grid.cellY(u) : grid.cellX(u); };
  auto cellV = [&](float v) { return kYMajor ? grid.cellX(v) : grid.cellY(v); };
  // the first column holds centres up to r behind the origin
  int cu = cellU(ou - static_cast<float>(su) * r);
  for (;;) {
    // this column's u-extent (border columns hold everything beyond the grid) clipped to the
    // centres within r of the segment
    const float colLo = cu == 0 ? -kInf : static_cast<float>(cu) * cell;
    const float colHi = cu == nu - 1 ? kInf : static_cast<float>(cu + 1) * cell;
    const float endU = ou + best.t * du, endV = ov + best.t * dv;
    const float a = std::max(colLo, std::min(ou, endU) - r);
    const float b = std::min(colHi, std::max(ou, endU) + r);
    if (a <= b) {
      // the v-extent of the band over [a, b], clipped to the segment's v-extent
      const float va = ov + (a - ou) * slope, vb = ov + (b - ou) * slope;
      const float vLo = std::max(std::min(va, vb) - band, std::min(ov, endV) - r);
      const float vHi = std::min(std::max(va, vb) + band, std::max(ov, endV) + r);
      const int v0 = cellV(vLo), v1 = cellV(vHi);
      for (int cv = v0; cv <= v1; ++cv) {
        const auto& items = kYMajor ? grid.cell(cv, cu) : grid.cell(cu, cv);
        for (const int32_t i : items) {
          if (!skip(i)) test(i, best);
        }
      }
    }
    // a circle centred beyond the next boundary is hit no earlier than (boundary -+ r - ou)/du
    const int next = cu + su;
    if (next < 0 || next >= nu) return;
    const float boundary = su > 0 ? colHi : colLo;
    if ((boundary - static_cast<float>(su) * r - ou) / du > best.t) return;
    cu = next;
  }
}

// the circles of one kind: through the grid when there is one, else every item
template <class Skip>
void castDiscs(const UniformGrid* grid, int count, const DiscTest& test, Nearest& best,
               Skip&& skip) {
  if (grid == nullptr) {
    for (int i = 0; i < count; ++i) {
      if (!skip(i)) test(i, best);
    }
  } else if (std::abs(test.dx) >= std::abs(test.dy)) {
    walkGrid<false>(*grid, test, best, skip);
  } else {
    walkGrid<true>(*grid, test, best, skip);
  }
}

}  // namespace

RayCaster::RayCaster(const Arena& arena, float maxRange) : arena_(arena), maxRange_(maxRange) {}

float RayCaster::castWalls(float ox, float oy, float dx, float dy, float limit) const {
  const uint8_t* steps = arena_.stepMap();
  const int width = arena_.width(), height = arena_.height();
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  float t = 0;
  float px = ox, py = oy;
  for (;;) {
    // the pixel holding the current point: outside the image is wall
    if (!(px >= 0 && py >= 0 && px < w && py < h)) return t;
    int ix = static_cast<int>(px), iy = static_cast<int>(py);
    int step = steps[iy * width + ix];
    if (step == 0) return t;
    if (step <= kShortestSphereStep) {
      // near a wall: exact pixel steps, distances measured from the origin
      const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
      float nextX = dx == 0 ? kInf : (static_cast<float>(dx > 0 ? ix + 1 : ix) - ox) / dx;
      float nextY = dy == 0 ? kInf : (static_cast<float>(dy > 0 ? iy + 1 : iy) - oy) / dy;
      const float deltaX = dx == 0 ? kInf : 1 / std::abs(dx);
      const float deltaY = dy == 0 ? kInf : 1 / std::abs(dy);
      do {
        if (nextX <= nextY) {
          t = nextX;
          ix += sx;
          nextX += deltaX;
        } else {
          t = nextY;
          iy += sy;
          nextY += deltaY;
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

RayHit RayCaster::cast(const RayScene& scene, float ox, float oy, float dx, float dy,
                       float range, int ignoreRobot) const {
  Nearest best{range};
  // robots, then tokens: the nearest circle bounds the wall march
  if (scene.robotCount > 0) {
    const DiscTest robots{ox, oy, dx, dy, scene.robotRadius,
                          scene.robotRadius * scene.robotRadius, scene.robotX, scene.robotY, 1};
    castDiscs(scene.robotGrid, scene.robotCount, robots, best,
              [ignoreRobot](int32_t i) { return i == ignoreRobot; });
  }
  if (scene.tokenCount > 0) {
    const DiscTest tokens{ox, oy, dx, dy, scene.tokenRadius,
                          scene.tokenRadius * scene.tokenRadius, scene.tokenX, scene.tokenY, 2};
    castDiscs(scene.tokenGrid, scene.tokenCount, tokens, best, [](int32_t) { return false; });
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
