// lane_walk.h — the grid walks of many rays at once: two flights of sixteen rays, each step of
// a flight testing four rays' current groups of four discs per 16-lane vector (AVX-512, where
// the processor has it), one group of a cell a ray and step or a pair of them.
//
// It is RayCaster's walk (Walk in ray_caster.cpp) done for a stream of rays: the same cells in
// the same order, the same single-precision operations on each disc, the same stop rule, so
// each ray ends with the nearest disc the one-ray walk finds, to the bit. What it saves is the
// one-ray walk's branches: how far a ray goes is a coin flip to the branch predictor, and a
// miss costs more than testing a cell. Here a ray that stops hands its slot to the next ray of
// the stream (an expansion and a blend), so the only branch left is "did any ray stop".
//
// A step's loads wait for the last step's walk, so where cells hold more than four discs a
// pair of groups a step (LaneGrid::groupsPerStep) walks in fewer, fuller steps; where most
// hold four or fewer, the pair's second group is an empty line tested for nothing. The pair
// tests a superset of one group's discs, each with the same operations, and the cell is done
// after the same discs: the same nearest hit either way.
#pragma once

#include <cstdint>

#include "swarmsim/sensors.h"
#include "spatial/ray_grid.h"
#include "spatial/wall_boxes.h"

namespace swarmsim {

// every array of LaneRays holds the stream's rays and then this many more entries, which
// laneWalk reads (and ignores) when the stream runs dry
inline constexpr int kLaneWalkPad = 16;
// the key of "no disc hit": above every disc key (ranks 1 and 2), at the rank of nothing (3)
inline constexpr int32_t kNothingKey = (3 << RayGrid::kRankShift) | RayGrid::kIndexMask;

// the rays, structure of arrays: origin, unit direction, the key a ray skips (its own robot's,
// or RayGrid::kNoKey), and the walk's start (RayCaster's Walk::start): cell, the ray
// parameters of the first x and y borders and the steps between borders (+inf along an axis
// the ray does not move on); the step signs follow from the direction (+1 where positive)
struct LaneRays {
  const float *ox, *oy, *dx, *dy;
  const int32_t* ignoreKey;
  const int32_t *cx, *cy;
  const float *nextX, *nextY, *stepX, *stepY;
};

// the grid the rays walk: RayGrid's groups, and per group what LaneIndex::word() packs
struct LaneGrid {
  const RayGrid::Group* groups;  // cell c's groups from groups + c * groupsPerCell
  int groupsPerCell;
  const int32_t* lines;  // per group (the same index), LaneIndex::word(...)
  int nx, ny;
  // where every robot has one radius and every token one (SceneGuarantees::sharedRadii): their
  // squares, r * r, taken by a disc's rank instead of its loaded radius (the same bits)
  bool sharedRadii = false;
  float robotR2 = 0, tokenR2 = 0;
  // how many of a cell's groups a ray's step tests: 1, or 2 (the pair 2k, 2k + 1, then the
  // next pair or cell; groupsPerCell must be even, as a RayGrid's is). The same hits either
  // way; two halve the steps through cells of more than four discs and test an empty group
  // in the others (RayCaster chooses by the grid's fill)
  int groupsPerStep = 1;
};

// per ray: the nearest disc hit no further than the range (its distance and key; the range and
// kNothingKey when none), and whether a cell walked is near a wall or the ray left the grid
struct LaneHits {
  float* t;
  int32_t* key;
  uint8_t* nearWall;
};

// where the walks start, written by laneStarts
struct LaneStarts {
  int32_t *cx, *cy;
  float *nextX, *nextY, *stepX, *stepY;
};

// a layout's rays as arrays (origin offsets in the robot frame, direction's cos and sin)
struct LaneLayout {
  const float *forward, *lateral, *rayCos, *raySin;
  int count;
};
// the rays of robots ID[j], j < ROBOTS (robot ID[j] at X[j], Y[j], heading cos and sin C[j],
// S[j]) as castFan computes them, robot by robot, the layout's rays in lanes: origin OX, OY,
// direction DX, DY and the robot's own key IGNORE, from entry 0; only where laneWalkSupported()
void laneGeometry(const LaneLayout& layout, int robots, const int32_t* id, const float* x,
                  const float* y, const float* c, const float* s, float* ox, float* oy, float* dx,
                  float* dy, int32_t* ignore);

// true when laneWalk can run here (built for x86-64 and the processor has AVX-512F)
bool laneWalkSupported();
// the walk starts of N rays from origins OX, OY and directions DX, DY (RayCaster's walkStart,
// sixteen at a time) through a grid of NX x NY cells of side CELL (INVERSE = 1.0f / CELL);
// only where laneWalkSupported()
void laneStarts(float cell, float inverse, int nx, int ny, const float* ox, const float* oy,
                const float* dx, const float* dy, int n, const LaneStarts& out);
// walks the N rays of RAYS through GRID up to RANGE into OUT, GRID.groupsPerStep groups a step
// (std::invalid_argument unless 1, or 2 with an even groupsPerCell); only where
// laneWalkSupported().
// CLEARORIGINS: the caller guarantees that every ray's origin lies inside the disc of its
// ignored key, at least 1 px from its edge, and inside no other disc of the grid (a robot's
// rays from within its body, robots not overlapping, no token under a robot): the walk then
// skips the tests for "origin inside a disc" and for the ignored key, whose entry from such an
// origin is negative and dropped like a miss; the same answers
void laneWalk(const LaneGrid& grid, const LaneRays& rays, int n, float range, const LaneHits& out,
              bool clearOrigins);

// the walls as laneFinish reads them: the arena's block map (RayCaster::finish's gate: a ray
// whose segment lies in a disc around its midpoint that the map clears meets no wall) and its
// wall boxes (WallBoxes::cast), when it has them
struct LaneWalls {
  const float* blockClearance;  // per block of 1 << blockShift px, row-major, blocksX a row
  int blocksX, blockShift;
  float width, height;          // the image's
  float margin;                 // px the block map must clear beyond the segment's half
  const WallBoxes::Box* boxes;  // nullptr: the arena's walls must be marched
  int boxCount;
};
// the token types as laneFinish reads them: TYPE[t] for token t, or, where PERTYPE > 0, the
// tokens in type-major order (t / perType, of TYPES types; the same values)
struct LaneTokenTypes {
  const int32_t* type;
  int perType, types;
};
// the readings OUT of the N rays from OX, OY along DX, DY whose nearest discs laneWalk left in
// HITS: RayCaster::finish's, sixteen rays at a time, token types from TYPES. A ray whose
// walls the gate does not clear meets the nearest wall box up to its disc; without boxes its
// number is left in MARCH instead (room for N), its reading at its disc's for the caller to
// march. Returns how many are left to march (0 with boxes); only where laneWalkSupported()
int laneFinish(const LaneWalls& walls, const float* ox, const float* oy, const float* dx,
               const float* dy, const LaneHits& hits, const LaneTokenTypes& types, int n,
               RayHit* out, int32_t* march);

}  // namespace swarmsim
