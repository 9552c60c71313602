// ray_caster.cpp — the fast ray caster: grid walks for circles, then the walls up to the hit
// (wall boxes, a WallIndex of them, or the march of wall_march.cpp).
#include "sense/ray_caster.h"

#include "sense/nearest_hit.h"
#include "sense/ray_disc.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "simd/float4.h"

namespace swarmsim {
namespace {

// castFan's scratch: the origins and directions of the rays in flight
constexpr int kMaxFan = 2;
constexpr float kInf = std::numeric_limits<float>::infinity();

using Nearest = NearestHit<float>;

// one ray against discs of one radius, one at a time (rayDisc)
struct DiscTest {
  float ox, oy, dx, dy;
  float radius;
  int rank;
  // offers the disc centred at (cx, cy) with id I to BEST when the ray hits it before BEST
  void operator()(float cx, float cy, int32_t i, Nearest& best) const {
    const RayDiscHit<float> at = rayDisc(cx - ox, cy - oy, radius, dx, dy, best.t, 0.0f);
    if (at.hit) best.offer(at.entry(0.0f), rank, i);
  }
};

// the ray's origin, direction and ignored key, once per lane
struct RayLanes {
  simd::Float4 ox, oy, dx, dy;
  simd::Int4 ignore;
  float originX, originY, directionX, directionY;  // the same, one lane
};

// offers the nearest discs of group G of CELL to BEST: rayDisc four discs at a time, which
// lanes hit first (a cheap mask, all clear for most groups), then their distances
inline void offerGroup(const RayGrid::CellView& cell, int first, const RayLanes& ray,
                       Nearest& best) {
  const RayGrid::Group& g = cell.groups[first / RayGrid::kLanes];
  const simd::Float4 zero = simd::zero4();
  const RayDiscHit<simd::Float4> at =
      rayDisc(simd::loadAligned(g.x) - ray.ox, simd::loadAligned(g.y) - ray.oy,
              simd::loadAligned(g.r), ray.dx, ray.dy, simd::splat(best.t), zero);
  // not the ignored robot (empty lanes' NaN centres fail every comparison)
  const simd::Mask4 hit = simd::andNot(simd::loadIntAligned(g.key) == ray.ignore, at.hit);
  if (simd::bits(hit) == 0) return;
  // the least distance of the four lanes (+inf where they miss)
  const simd::Float4 t = simd::select(hit, at.entry(zero), simd::splat(kInf));
  const float nearest = simd::minAcross(t);
  if (nearest <= best.t) {
    // the lanes at that distance (nearly always one), ties broken by NearestHit
    unsigned lanes = simd::bits(t == simd::splat(nearest));
    while (lanes != 0) {
      const int32_t key = g.key[__builtin_ctz(lanes)];
      lanes &= lanes - 1;
      best.offer(nearest, RayGrid::rankOf(key), RayGrid::indexOf(key));
    }
  }
}

// offers the nearest discs of cell C to BEST, four lanes at a time
inline void offerCell(const RayGrid& grid, int c, const RayLanes& ray, Nearest& best) {
  const RayGrid::CellView cell = grid.cell(c);
  // the first group whether or not the cell holds anything (its empty lanes are NaN, which
  // no test accepts): a branch on "empty" would be a coin flip; further groups are rare
  offerGroup(cell, 0, ray, best);
  if (cell.count > RayGrid::kLanes) [[unlikely]] {
    for (int first = RayGrid::kLanes; first < cell.count; first += RayGrid::kLanes) {
      offerGroup(cell, first, ray, best);
    }
  }
}

// a walk through the cells the ray passes through, in order (Amanatides-Woo), testing the
// discs stored in each; a disc is stored in every cell it overlaps, so the cell holding a hit
// point holds the disc, and the walk ends in the first cell whose exit lies beyond the nearest
// hit. The ray up to that hit lies in the cells walked: nearWall ends up set when one of them
// is near a wall (per the wall cells, all of them when there are none) or the ray left the grid.
struct Walk {
  int cx, cy, sx, sy;
#if SWARMSIM_SIMD_SSE2
  // the ray parameters of the next x and y cell borders, and the steps between borders, as
  // [x, y, 0, 0]: the chain from one cell to the next stays in vector registers
  __m128 next, span;
#else
  float nextX, nextY, stepX, stepY;
#endif
  uint8_t nearWall;

  static Walk start(const RayGrid& grid, const RayLanes& ray, const uint8_t* wallCells) {
    const CellWalkStart at =
        cellWalkStart(grid.layout(), ray.originX, ray.originY, ray.directionX, ray.directionY);
    Walk w;
    w.nearWall = wallCells == nullptr ? 1 : 0;
    w.cx = at.cx;
    w.cy = at.cy;
    w.sx = at.sx;
    w.sy = at.sy;
#if SWARMSIM_SIMD_SSE2
    w.next = _mm_setr_ps(at.nextX, at.nextY, 0, 0);
    w.span = _mm_setr_ps(at.stepX, at.stepY, 0, 0);
#else
    w.nextX = at.nextX;
    w.nextY = at.nextY;
    w.stepX = at.stepX;
    w.stepY = at.stepY;
#endif
    return w;
  }

  // this cell's discs; then false when the walk is over, else on to the next cell
  [[gnu::always_inline]] bool step(const RayGrid& grid, const RayLanes& ray,
                                   const uint8_t* wallCells, Nearest& best) {
    const int nx = grid.nx(), ny = grid.ny();
    const int c = cy * nx + cx;
    offerCell(grid, c, ray, best);
    if (wallCells != nullptr) nearWall |= wallCells[c];
#if SWARMSIM_SIMD_SSE2
    // a hit no further than this cell's exit cannot be beaten by a later cell
    const __m128 swapped = _mm_shuffle_ps(next, next, _MM_SHUFFLE(3, 2, 0, 1));
    const float exit = _mm_cvtss_f32(_mm_min_ss(next, swapped));
    if (best.t <= exit) return false;
    // the next cell, chosen without a branch (the choice is a coin flip to the predictor):
    // lane 0 all bits set when the ray leaves across x; the steps masked to [x, not x] (a masked
    // step adds +0)
    const __m128 acrossX = _mm_cmplt_ss(next, swapped);
    const __m128 flipY = _mm_castsi128_ps(_mm_setr_epi32(0, -1, 0, 0));
    next =
        _mm_add_ps(next, _mm_and_ps(span, _mm_xor_ps(_mm_shuffle_ps(acrossX, acrossX, 0), flipY)));
    const uint32_t alongX = 0u - static_cast<uint32_t>(_mm_movemask_ps(acrossX) & 1);
#else
    // a hit no further than this cell's exit cannot be beaten by a later cell
    const float exit = std::min(nextX, nextY);
    if (best.t <= exit) return false;
    // the next cell, chosen without a branch (the choice is a coin flip to the predictor):
    // all bits set when the ray leaves across x, masking the steps (a masked step adds +0)
    const uint32_t alongX = 0u - static_cast<uint32_t>(nextX < nextY);
    nextX += std::bit_cast<float>(std::bit_cast<uint32_t>(stepX) & alongX);
    nextY += std::bit_cast<float>(std::bit_cast<uint32_t>(stepY) & ~alongX);
#endif
    cx += static_cast<int>(static_cast<uint32_t>(sx) & alongX);
    cy += static_cast<int>(static_cast<uint32_t>(sy) & ~alongX);
    if (static_cast<unsigned>(cx) >= static_cast<unsigned>(nx) ||
        static_cast<unsigned>(cy) >= static_cast<unsigned>(ny)) {
      nearWall = 1;
      return false;
    }
    return true;
  }
};

// the key a ray skips: its own robot's (none for a negative index)
inline int32_t ignoredKey(int ignoreRobot) {
  return ignoreRobot >= 0 ? RayGrid::robotKey(ignoreRobot) : RayGrid::kNoKey;
}

// the ray's lanes: its origin, direction and ignored key broadcast
inline RayLanes rayLanes(float ox, float oy, float dx, float dy, int32_t ignoreKey) {
  RayLanes ray;
  ray.ox = simd::splat(ox);
  ray.oy = simd::splat(oy);
  ray.dx = simd::splat(dx);
  ray.dy = simd::splat(dy);
  ray.ignore = simd::splatInt(ignoreKey);
  ray.originX = ox;
  ray.originY = oy;
  ray.directionX = dx;
  ray.directionY = dy;
  return ray;
}

}  // namespace

RayCaster::RayCaster(const Arena& arena, float maxRange, float cellSize)
    : arena_(arena), maxRange_(maxRange) {
  if (cellSize <= 0) return;
  // the cells near walls: a wall pixel (or the outside) within the margin of the square
  wallLayout_ =
      CellLayout(static_cast<float>(arena.width()), static_cast<float>(arena.height()), cellSize);
  wallCells_.assign(static_cast<size_t>(wallLayout_.cells()), 0);
  for (int cy = 0; cy < wallLayout_.ny; ++cy) {
    for (int cx = 0; cx < wallLayout_.nx; ++cx) {
      const int x0 =
          static_cast<int>(std::floor(static_cast<float>(cx) * cellSize)) - kWallCellMargin;
      const int x1 =
          static_cast<int>(std::ceil(static_cast<float>(cx + 1) * cellSize)) + kWallCellMargin;
      const int y0 =
          static_cast<int>(std::floor(static_cast<float>(cy) * cellSize)) - kWallCellMargin;
      const int y1 =
          static_cast<int>(std::ceil(static_cast<float>(cy + 1) * cellSize)) + kWallCellMargin;
      bool near = false;
      for (int y = y0; y < y1 && !near; ++y)
        for (int x = x0; x < x1 && !near; ++x) near = arena.wall(x, y);
      wallCells_[static_cast<size_t>(cy) * wallLayout_.nx + cx] = near ? 1 : 0;
    }
  }
}

RayHit RayCaster::cast(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
                       int ignoreRobot) const {
  return castInline(scene, ox, oy, dx, dy, range, ignoreRobot);
}

// (with GCC also compiled for x86-64-v4, chosen at load time where the processor has it: 2-4%
// faster with its three-operand forms and 32 vector registers; the same IEEE operations, so the
// same bits, since nothing is fused into multiply-adds. Clang 14 does not export a member
// function's clones under its own name, so there it is one version, as in the scalar build.)
#if defined(__GNUC__) && !defined(__clang__) && !defined(SWARMSIM_SIMD_SCALAR)
#define SWARMSIM_FAN_CLONES __attribute__((target_clones("arch=x86-64-v4", "default")))
#else
#define SWARMSIM_FAN_CLONES
#endif
SWARMSIM_FAN_CLONES void RayCaster::castFan(const RayScene& scene, float x, float y, float c,
                                            float s, const RaySpec* rays, const float* rayCos,
                                            const float* raySin, int count, float range,
                                            int ignoreRobot, RayHit* out) const {
  // origin and direction of ray k: the layout's offsets and angle turned by the heading
  float ox[kMaxFan], oy[kMaxFan], dx[kMaxFan], dy[kMaxFan];
  const auto geometry = [&](int k, int j) {
    const RaySpec& ray = rays[k];
    ox[j] = x + ray.forward * c - ray.lateral * s;
    oy[j] = y + ray.forward * s + ray.lateral * c;
    dx[j] = c * rayCos[k] - s * raySin[k];
    dy[j] = s * rayCos[k] + c * raySin[k];
  };
  int k = 0;
  if (scene.grid != nullptr) {
    // rays two at a time, their walks interleaved: two independent chains of loads and
    // branches for the processor to overlap
    const RayGrid& grid = *scene.grid;
    const uint8_t* wallCells = wallCellsFor(grid);
    const int32_t ignoreKey = ignoredKey(ignoreRobot);
    for (; k + 1 < count; k += 2) {
      geometry(k, 0);
      geometry(k + 1, 1);
      const RayLanes a = rayLanes(ox[0], oy[0], dx[0], dy[0], ignoreKey);
      const RayLanes b = rayLanes(ox[1], oy[1], dx[1], dy[1], ignoreKey);
      Walk wa = Walk::start(grid, a, wallCells), wb = Walk::start(grid, b, wallCells);
      Nearest na{range}, nb{range};
      bool goA = true, goB = true;
      while (goA && goB) {
        goA = wa.step(grid, a, wallCells, na);
        goB = wb.step(grid, b, wallCells, nb);
      }
      while (goA) goA = wa.step(grid, a, wallCells, na);
      while (goB) goB = wb.step(grid, b, wallCells, nb);
      out[k] = finish(scene, ox[0], oy[0], dx[0], dy[0], na, wa.nearWall != 0);
      out[k + 1] = finish(scene, ox[1], oy[1], dx[1], dy[1], nb, wb.nearWall != 0);
    }
  }
  // the rest one at a time
  for (; k < count; ++k) {
    geometry(k, 0);
    out[k] = castInline(scene, ox[0], oy[0], dx[0], dy[0], range, ignoreRobot);
  }
}

const uint8_t* RayCaster::wallCellsFor(const RayGrid& grid) const {
  const bool sameCells = !wallCells_.empty() && wallLayout_.size == grid.cellSize() &&
                         wallLayout_.nx == grid.nx() && wallLayout_.ny == grid.ny();
  return sameCells ? wallCells_.data() : nullptr;
}

[[gnu::always_inline]] inline RayHit RayCaster::castInline(const RayScene& scene, float ox,
                                                           float oy, float dx, float dy,
                                                           float range, int ignoreRobot) const {
  Nearest best{range};
  bool nearWalls = true;
  if (scene.grid != nullptr) {
    // the cells along the ray, nearest first (on a local nearest hit, which the compiler then
    // keeps in registers: it cannot alias the grid)
    const RayGrid& grid = *scene.grid;
    const uint8_t* wallCells = wallCellsFor(grid);
    const RayLanes ray = rayLanes(ox, oy, dx, dy, ignoredKey(ignoreRobot));
    Walk walk = Walk::start(grid, ray, wallCells);
    Nearest nearest = best;
    while (walk.step(grid, ray, wallCells, nearest)) {
    }
    best = nearest;
    nearWalls = walk.nearWall != 0;
  } else {
    // no grids: every live token and every other robot
    const float rt = scene.tokenRadius, rr = scene.robotRadius;
    const DiscTest tokens{ox, oy, dx, dy, rt, kTokenRank};
    const DiscTest robots{ox, oy, dx, dy, rr, kRobotRank};
    for (int i = 0; i < scene.tokenCount; ++i) {
      if (scene.tokenAlive == nullptr || scene.tokenAlive[i]) {
        tokens(scene.tokenX[i], scene.tokenY[i], i, best);
      }
    }
    for (int i = 0; i < scene.robotCount; ++i) {
      if (i != ignoreRobot) robots(scene.robotX[i], scene.robotY[i], i, best);
    }
  }
  return finish(scene, ox, oy, dx, dy, best, nearWalls);
}

[[gnu::always_inline]] inline RayHit RayCaster::finish(const RayScene& scene, float ox, float oy,
                                                       float dx, float dy, NearestHit<float> best,
                                                       bool nearWalls) const {
  // walls win ties (a ray that stayed in cells far from walls cannot hit one, nor one whose
  // segment lies in a disc around its midpoint that the block map says is clear of walls)
  // (the block map read for every ray and the two tests combined without a branch: one branch
  // on "near a wall" alone would be mispredicted for one ray in six)
  const float half = 0.5f * best.t;
  const bool clear =
      arena_.blockClearance(ox + half * dx, oy + half * dy) >= half + kWallCellMargin;
  const bool wallsAhead = static_cast<bool>(static_cast<int>(nearWalls) & static_cast<int>(!clear));
  const float wallT = wallsAhead ? castWalls(ox, oy, dx, dy, best.t) : -1.0f;
  if (wallT >= 0) best = Nearest{wallT, 0, -1};
  // the reading, by rank without branches (the kind of hit is hard to predict)
  static constexpr HitKind kKinds[4] = {HitKind::Wall, HitKind::Robot, HitKind::Token,
                                        HitKind::Nothing};
  // (nothing hit leaves the nearest at the range with index -1, a wall has index -1 too)
  static constexpr int32_t kNoType = -1;
  const int32_t* type = best.rank == kTokenRank ? scene.tokenType + best.index : &kNoType;
  RayHit hit;
  hit.distance = best.t;
  hit.kind = kKinds[best.rank];
  hit.index = best.index;
  hit.type = *type;
  return hit;
}

}  // namespace swarmsim
