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

// visits the occupied grid cells that can hold the centre of a circle of radius TEST.radius
// touching the ray from t = 0 to t = best.t (which shrinks as hits are found). The cells are
// scanned by lines across the ray's minor axis v (rows for a ray closer to x, columns for one
// closer to y), so a line spans many cells along the major axis u and its occupancy bits skip
// empty cells a word at a time. Lines go in the ray's v direction and cells within a line in
// its u direction; both stop once no circle centred further on could be hit before best.t.
template <bool kYMajor, class Skip>
void scanLines(const UniformGrid& grid, const DiscTest& test, Nearest& best, Skip&& skip) {
  const float ou = kYMajor ? test.oy : test.ox, ov = kYMajor ? test.ox : test.oy;
  const float du = kYMajor ? test.dy : test.dx, dv = kYMajor ? test.dx : test.dy;
  const int nu = kYMajor ? grid.ny() : grid.nx(), nv = kYMajor ? grid.nx() : grid.ny();
  const float cell = grid.cellSize(), r = test.radius;
  const int su = du > 0 ? 1 : -1, sv = dv >= 0 ? 1 : -1;
  // the centre line is v(u) = ov + (u - ou) * slope; centres within r of it lie within band
  const float band = r / std::abs(du);
  const float uPerV = dv != 0 ? du / dv : 0;
  // reciprocals for the pruning bounds (a rounding there only matters in exact ties)
  const float invDu = 1 / du, invDv = dv != 0 ? 1 / dv : 0;
  auto cellU = [&](float u) { return kYMajor ? grid.cellY(u) : grid.cellX(u); };
  auto cellV = [&](float v) { return kYMajor ? grid.cellX(v) : grid.cellY(v); };
  const int lastLine = cellV(ov + best.t * dv + static_cast<float>(sv) * r);
  for (int lv = cellV(ov - static_cast<float>(sv) * r);; lv += sv) {
    // this line's v-extent (border lines hold everything beyond the grid)
    const float vLo = lv == 0 ? -kInf : static_cast<float>(lv) * cell;
    const float vHi = lv == nv - 1 ? kInf : static_cast<float>(lv + 1) * cell;
    // a circle centred in this line or beyond is hit no earlier than its near boundary -+ r
    if (dv != 0 && ((sv > 0 ? vLo - r : vHi + r) - ov) * invDv > best.t) return;
    // the u-interval where the band crosses this line, within r of the segment
    const float endU = ou + best.t * du;
    float lo = std::min(ou, endU) - r, hi = std::max(ou, endU) + r;
    if (dv != 0) {
      const float uA = ou + (vLo - band - ov) * uPerV, uB = ou + (vHi + band - ov) * uPerV;
      lo = std::max(lo, std::min(uA, uB));
      hi = std::min(hi, std::max(uA, uB));
    } else if (ov < vLo - band || ov > vHi + band) {
      lo = kInf;
    }
    if (lo <= hi) {
      // occupied cells from c0 to c1 in the ray's u direction
      const int first = cellU(su > 0 ? lo : hi), last = cellU(su > 0 ? hi : lo);
      const int c0 = std::min(first, last), c1 = std::max(first, last);
      const uint64_t* bits = kYMajor ? grid.colBits(lv) : grid.rowBits(lv);
      const int wFirst = (su > 0 ? c0 : c1) >> 6, wLast = (su > 0 ? c1 : c0) >> 6;
      for (int w = wFirst;; w += su) {
        // this word's bits within [c0, c1]
        const int base = w * 64;
        uint64_t word = bits[w];
        if (c0 > base) word &= ~uint64_t{0} << (c0 - base);
        if (c1 < base + 63) word &= ~uint64_t{0} >> (base + 63 - c1);
        bool lineDone = w == wLast;
        while (word != 0) {
          const int bit = su > 0 ? __builtin_ctzll(word) : 63 - __builtin_clzll(word);
          word &= ~(uint64_t{1} << bit);
          const int cu = base + bit;
          // a circle centred in this cell or beyond is hit no earlier than its near side -+ r
          const float near = su > 0 ? (cu == 0 ? -kInf : static_cast<float>(cu) * cell - r)
                                    : (cu == nu - 1 ? kInf : static_cast<float>(cu + 1) * cell + r);
          if ((near - ou) * invDu > best.t) {
            lineDone = true;
            break;
          }
          for (const int32_t i : kYMajor ? grid.cell(lv, cu) : grid.cell(cu, lv)) {
            if (!skip(i)) test(i, best);
          }
        }
        if (lineDone) break;
      }
    }
    if (lv == lastLine || lv + sv < 0 || lv + sv >= nv) return;
  }
}

// scanLines on local copies of the ray and the nearest hit: stores to the nearest hit then
// cannot alias the grid or the ray, so the compiler keeps them in registers
template <bool kYMajor, class Skip>
void scanGrid(const UniformGrid& grid, const DiscTest& test, Nearest& best, Skip&& skip) {
  const DiscTest ray = test;
  Nearest nearest = best;
  scanLines<kYMajor>(grid, ray, nearest, skip);
  best = nearest;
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
    scanGrid<false>(*grid, test, best, skip);
  } else {
    scanGrid<true>(*grid, test, best, skip);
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

RayHit RayCaster::cast(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
                       int ignoreRobot) const {
  Nearest best{range};
  // tokens, then robots (ranks settle ties whatever the order): tokens are the many small
  // circles, so their nearest hit usually shortens the robot scan, and both bound the walls
  if (scene.tokenCount > 0) {
    const DiscTest tokens{ox,
                          oy,
                          dx,
                          dy,
                          scene.tokenRadius,
                          scene.tokenRadius * scene.tokenRadius,
                          scene.tokenX,
                          scene.tokenY,
                          2};
    castDiscs(scene.tokenGrid, scene.tokenCount, tokens, best, [](int32_t) { return false; });
  }
  if (scene.robotCount > 0) {
    const DiscTest robots{ox,
                          oy,
                          dx,
                          dy,
                          scene.robotRadius,
                          scene.robotRadius * scene.robotRadius,
                          scene.robotX,
                          scene.robotY,
                          1};
    castDiscs(scene.robotGrid, scene.robotCount, robots, best,
              [ignoreRobot](int32_t i) { return i == ignoreRobot; });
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
