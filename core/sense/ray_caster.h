// ray_caster.h — ray sensors: a fast caster and the exact reference it is tested against.
//
// The fast caster first walks the cells the ray passes through (a DDA over a RayGrid that
// holds each disc in every cell it overlaps, nearest cell first, testing a cell's discs four
// at a time and stopping in the first cell whose exit lies beyond the nearest hit), then finds
// the first wall up to that hit, unless the cells walked are all far from walls: where the
// arena is a few wall boxes (the study's walled square is four), the nearest box the ray enters
// (WallBoxes, a slab test per box); in an arena of more boxes, the same boxes listed by cell
// (WallIndex: the ray walks the cells, testing theirs). The march of the wall bitmap remains
// (marchWalls, for the tests and the reference's checks): sphere steps on the arena's
// free-radius maps (per block far from walls, per pixel near them), and exact pixel steps
// (Amanatides-Woo) where the map says a wall is within 2 px. All give the same distance.
#pragma once

#include <cstdint>
#include <vector>

#include "sense/lane_index.h"
#include "sense/nearest_hit.h"
#include "swarmsim/sensors.h"
#include "arena/arena.h"
#include "spatial/cell_layout.h"
#include "spatial/ray_grid.h"

namespace swarmsim {

// the circles a ray can hit this step (robots and live tokens)
struct RayScene {
  const float* robotX = nullptr;
  const float* robotY = nullptr;
  int robotCount = 0;
  float robotRadius = 16;
  const float* tokenX = nullptr;
  const float* tokenY = nullptr;
  const int32_t* tokenType = nullptr;
  int tokenCount = 0;
  float tokenRadius = 4;
  const uint8_t* tokenAlive = nullptr;  // null = every token is live
  // robots and live tokens by cell; null: every robot and live token is tested
  const RayGrid* grid = nullptr;
};

// what the caller (the world) guarantees of a scene and its rays, beyond what RayScene says:
// promises that let castFans' lane walks skip work, with the same answers. None by default;
// a promise that does not hold gives wrong readings
struct SceneGuarantees {
  // every cast ray starts inside its own robot's body, at least 1 px from its edge, and in no
  // other disc (see laneWalk): the world's sensing with a layout of such origins, since robots
  // never overlap and no token lies under a robot when the rays are cast
  bool clearOrigins = false;
  // every robot disc of the grid has the radius robotRadius and every token disc tokenRadius
  // (the world inserts them so), which lets the lane walks take a disc's radius from its kind
  bool sharedRadii = false;
  // tokens in type-major order, TOKENSPERTYPE of each of TOKENTYPES types (token t of type
  // t / tokensPerType, as tokenType says too), which lets the lane walks' readings work a
  // token's type out instead of gathering it; 0: only tokenType tells
  int tokensPerType = 0, tokenTypes = 0;
};

// whether every ray of the layout RAYS starts within a robot body of radius ROBOTRADIUS, at
// least 1 px from its edge: where robots never overlap and no token lies under a robot, the
// condition of SceneGuarantees::clearOrigins
inline bool originsWellInside(const std::vector<RaySpec>& rays, float robotRadius) {
  const float inner = robotRadius - 1.0f;
  if (!(inner > 0)) return false;
  for (const RaySpec& ray : rays) {
    if (!(ray.forward * ray.forward + ray.lateral * ray.lateral <= inner * inner)) return false;
  }
  return true;
}

class RayCaster {
 public:
  // ARENA must outlive the caster; MAXRANGE is the longest range cast() will be asked for.
  // With a CELLSIZE, the caster marks the cells of that size near a wall pixel, and a ray
  // walking a RayGrid of that geometry only marches the walls when it passed such a cell.
  RayCaster(const Arena& arena, float maxRange, float cellSize = 0);
  // the first hit along origin + t * (dx, dy), (dx, dy) a unit vector, 0 <= t <= range; circles
  // are solid discs (a disc holding the origin is hit at 0), robot IGNORE (the ray's own robot)
  // is skipped; ties go to walls, then robots, then tokens, then the lowest index
  RayHit cast(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
              int ignoreRobot) const;
  // a robot's rays: robot at (X, Y) with heading cos and sin (C, S), COUNT rays of RAYS (their
  // angles' cos and sin in RAYCOS, RAYSIN) into OUT, each exactly as cast() gives it
  void castFan(const RayScene& scene, float x, float y, float c, float s, const RaySpec* rays,
               const float* rayCos, const float* raySin, int count, float range, int ignoreRobot,
               RayHit* out) const;
  // the fans of robots [BEGIN, END) of the scene, robot i at (X[i], Y[i]) with heading cos and
  // sin (C[i], S[i]), skipping itself: its COUNT rays into OUT[(i - BEGIN) * COUNT ...], each
  // exactly as castFan() gives it, faster where the caller makes PROMISES. With a grid, on a
  // processor with AVX-512, the rays' grid walks run in lanes, two flights of sixteen rays
  // (laneWalk), with the lane index of follow() when it is the grid's as it is; else robot by
  // robot.
  void castFans(const RayScene& scene, const SceneGuarantees& promises, int begin, int end,
                const float* x, const float* y, const float* c, const float* s,
                const RaySpec* rays, const float* rayCos, const float* raySin, int count,
                float range, RayHit* out) const;
  // the same for robots ORDER[k], k in [BEGIN, END), in that order: robot i's COUNT rays into
  // OUT[i * COUNT ...], each exactly as castFan() gives it. An order that puts robots near
  // each other next to each other (the world's: by cell) walks cells a neighbour's rays have
  // just brought into the cache
  void castFansInOrder(const RayScene& scene, const SceneGuarantees& promises,
                       const int32_t* order, int begin, int end, const float* x, const float* y,
                       const float* c, const float* s, const RaySpec* rays, const float* rayCos,
                       const float* raySin, int count, float range, RayHit* out) const;
  // keeps the lane walk's index of GRID (which must outlive the caster's casts on it) up to
  // date: call after GRID changed and before casting on it, never during a cast (the world
  // calls it between steps). Without it castFans builds the index each call, the same words
  void follow(const RayGrid& grid) { lanes_.follow(grid, wallCellsFor(grid)); }
  // how castFans' lane walks go through a cell's groups: by the grid's fill (a pair of groups
  // a step where at least one cell in three holds more than four discs, else one group), or
  // always one or two; the same readings every way (the forced ways are for the tests, which
  // hold each to the one-ray fans)
  enum class LaneSteps { ByFill, OneGroup, TwoGroups };
  void setLaneSteps(LaneSteps steps) { laneSteps_ = steps; }
  // the groups a step by the grid's fill: MULTIGROUPCELLS of CELLS hold more than four discs
  static int groupsPerStepByFill(int multiGroupCells, int cells) {
    return 3 * static_cast<int64_t>(multiGroupCells) >= static_cast<int64_t>(cells) ? 2 : 1;
  }
  // the distance along the ray to the first wall pixel square within LIMIT, or a negative
  // number when there is none (exact to float rounding): from the wall boxes when the arena is
  // few enough of them, else from them by cell (the march where there is no index)
  float castWalls(float ox, float oy, float dx, float dy, float limit) const {
    const WallBoxes& boxes = arena_.wallBoxes();
    if (boxes.usable()) return boxes.cast(ox, oy, dx, dy, limit);
    const WallIndex& index = arena_.wallIndex();
    return index.usable() ? index.cast(ox, oy, dx, dy, limit) : marchWalls(ox, oy, dx, dy, limit);
  }
  // the same by marching the wall bitmap, whatever the arena
  float marchWalls(float ox, float oy, float dx, float dy, float limit) const;
  float maxRange() const { return maxRange_; }
  // the cells near a wall, one byte per cell, when they share GRID's geometry, else null
  // (every ray marches the walls); the wall bit of the lane index
  const uint8_t* wallCellsFor(const RayGrid& grid) const;

 private:
  // a cell counts as near a wall when a wall pixel lies within this many px of its square
  // (far more than the float error of the cell walk, which may cut a corner cell by 1e-4 px)
  static constexpr int kWallCellMargin = 2;
  // castFans and castFansInOrder: robot ORDER[k] (nullptr: k) for k in [BEGIN, END), robot i's
  // rays into OUT[(i - OUTBASE) * COUNT ...]
  void castFansOf(const RayScene& scene, const SceneGuarantees& promises, const int32_t* order,
                  int begin, int end, const float* x, const float* y, const float* c,
                  const float* s, const RaySpec* rays, const float* rayCos, const float* raySin,
                  int count, float range, RayHit* out, int outBase) const;
  RayHit castInline(const RayScene& scene, float ox, float oy, float dx, float dy, float range,
                    int ignoreRobot) const;
  // the walls up to the nearest disc BEST (marched unless NEARWALLS is false or the block map
  // clears the segment), then the reading
  RayHit finish(const RayScene& scene, float ox, float oy, float dx, float dy,
                NearestHit<float> best, bool nearWalls) const;
  const Arena& arena_;
  float maxRange_;
  // per cell of wallLayout_ (none without a cell size): 1 when a wall pixel or the image
  // edge lies within kWallCellMargin px of the cell's square
  CellLayout wallLayout_;
  std::vector<uint8_t> wallCells_;
  // the lane walk's words of the grid follow() was last given
  LaneIndex lanes_;
  LaneSteps laneSteps_ = LaneSteps::ByFill;
};

// the exact reference: pixel-exact marching over the wall bitmap (the entry point of the first
// wall pixel square along the ray) and exact ray-circle intersection against every circle.
RayHit castReference(const Arena& arena, const RayScene& scene, float ox, float oy, float dx,
                     float dy, float range, int ignoreRobot);

}  // namespace swarmsim
