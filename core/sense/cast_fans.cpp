// cast_fans.cpp — RayCaster::castFans: every robot's rays as streams of the lane walks, or
// castFan robot by robot where the lanes do not run.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "sense/lane_walk.h"
#include "sense/ray_caster.h"

namespace swarmsim {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

void RayCaster::castFans(const RayScene& scene, const SceneGuarantees& promises, int begin,
                         int end, const float* x, const float* y, const float* c, const float* s,
                         const RaySpec* rays, const float* rayCos, const float* raySin, int count,
                         float range, RayHit* out) const {
  castFansOf(scene, promises, nullptr, begin, end, x, y, c, s, rays, rayCos, raySin, count, range,
             out, begin);
}

void RayCaster::castFansInOrder(const RayScene& scene, const SceneGuarantees& promises,
                                const int32_t* order, int begin, int end, const float* x,
                                const float* y, const float* c, const float* s,
                                const RaySpec* rays, const float* rayCos, const float* raySin,
                                int count, float range, RayHit* out) const {
  castFansOf(scene, promises, order, begin, end, x, y, c, s, rays, rayCos, raySin, count, range,
             out, 0);
}

void RayCaster::castFansOf(const RayScene& scene, const SceneGuarantees& promises,
                           const int32_t* order, int begin, int end, const float* x,
                           const float* y, const float* c, const float* s, const RaySpec* rays,
                           const float* rayCos, const float* raySin, int count, float range,
                           RayHit* out, int outBase) const {
  // robot k of the call: order[k], or k itself; its rays into out[(robot - outBase) * count ...]
  const auto robotAt = [order](int k) { return order != nullptr ? order[k] : k; };
  const auto fanOf = [out, outBase, count](int robot) {
    return out + static_cast<ptrdiff_t>(robot - outBase) * static_cast<ptrdiff_t>(count);
  };
  // the rays in streams of whole fans, up to kStream rays, each ray's geometry and walk start
  // as castFan's; robot by robot without a grid, without AVX-512, or for a fan over kStream
  // (1024: a hundred robots' eight rays are one stream, whose flights run dry once per step
  // instead of twice; 2.5-4% faster sense than 512, senseLive in turns, the stack's arrays
  // ~75 KB)
  constexpr int kStream = 1024;
  if (scene.grid == nullptr || count <= 0 || count > kStream || !laneWalkSupported()) {
    for (int k = begin; k < end; ++k) {
      const int i = robotAt(k);
      castFan(scene, x[i], y[i], c[i], s[i], rays, rayCos, raySin, count, range, i, fanOf(i));
    }
    return;
  }
  constexpr int kSlots = kStream + kLaneWalkPad;
  alignas(64) float ox[kSlots], oy[kSlots], dx[kSlots], dy[kSlots];
  alignas(64) float nextX[kSlots], nextY[kSlots], stepX[kSlots], stepY[kSlots];
  alignas(64) int32_t ignore[kSlots], cx[kSlots], cy[kSlots];
  alignas(64) float hitT[kStream];
  alignas(64) int32_t hitKey[kStream];
  alignas(64) uint8_t nearWall[kStream];
  const RayGrid& grid = *scene.grid;
  // the groups as laneWalk reads them: a further group in the cell, near a wall, in one word
  // (LaneIndex); the index follow() keeps when it is this grid's as it is now (the world's),
  // else built here
  const int cellCount = grid.nx() * grid.ny(), per = grid.groupsPerCell();
  const uint8_t* wallCells = wallCellsFor(grid);
  const int32_t* words = lanes_.words();
  int multiGroupCells = lanes_.multiGroupCells();
  if (!lanes_.current(grid, wallCells)) {
    thread_local std::vector<int32_t> built;
    built.resize(static_cast<size_t>(cellCount) * static_cast<size_t>(per));
    LaneIndex::build(grid, wallCells, built.data());
    words = built.data();
    multiGroupCells = LaneIndex::multiGroupCellsOf(grid);
  }
  LaneGrid lanes{grid.groups(), per, words, grid.nx(), grid.ny()};
  // a pair of groups a step where many cells hold more than one: fewer steps, each testing
  // twice the discs (pairs against one group, the time's paired medians in three series of
  // 11-15 rounds: senseInRun abundant 0.88-0.92, balanced 0.93-0.99, scarce 0.93-1.17,
  // senseLive at 10,000 robots 0.78-0.94; 76%, 48%, 14% and 39-46% of their cells hold more
  // than four discs, the last falling as the large swarm eats its tokens: hence one in three)
  lanes.groupsPerStep = laneSteps_ == LaneSteps::ByFill
                            ? groupsPerStepByFill(multiGroupCells, cellCount)
                            : (laneSteps_ == LaneSteps::TwoGroups ? 2 : 1);
  lanes.sharedRadii = promises.sharedRadii;
  lanes.robotR2 = scene.robotRadius * scene.robotRadius;
  lanes.tokenR2 = scene.tokenRadius * scene.tokenRadius;
  const LaneRays stream{ox, oy, dx, dy, ignore, cx, cy, nextX, nextY, stepX, stepY};
  const LaneHits hits{hitT, hitKey, nearWall};
  const LaneStarts starts{cx, cy, nextX, nextY, stepX, stepY};
  // the layout as arrays
  alignas(64) float forward[kStream], lateral[kStream];
  for (int k = 0; k < count; ++k) {
    forward[k] = rays[k].forward;
    lateral[k] = rays[k].lateral;
  }
  const LaneLayout layout{forward, lateral, rayCos, raySin, count};
  // the walls as RayCaster::finish reads them
  const WallBoxes& boxes = arena_.wallBoxes();
  const LaneWalls walls{arena_.blockClearanceMap(),
                        arena_.blocksX(),
                        Arena::kBlockShift,
                        static_cast<float>(arena_.width()),
                        static_cast<float>(arena_.height()),
                        static_cast<float>(kWallCellMargin),
                        boxes.usable() ? boxes.boxes().data() : nullptr,
                        static_cast<int>(boxes.boxes().size())};
  alignas(64) int32_t march[kStream];
  const LaneTokenTypes tokenTypes{scene.tokenType, promises.tokensPerType, promises.tokenTypes};
  // a stream's robots (their numbers, centres, headings' cos and sin), gathered in the order
  // given; and its readings, written to the robots' fans after
  alignas(64) int32_t id[kStream];
  alignas(64) float rx[kStream], ry[kStream], rc[kStream], rs[kStream];
  thread_local std::vector<RayHit> gatheredStore;
  if (order != nullptr && gatheredStore.size() < static_cast<size_t>(kStream)) {
    gatheredStore.resize(kStream);
  }
  RayHit* gathered = gatheredStore.data();
  const int robotsPerStream = kStream / count;
  for (int from = begin; from < end; from += robotsPerStream) {
    const int to = std::min(end, from + robotsPerStream);
    const int m = to - from, n = m * count;
    // (in index order the robots' own arrays from FROM; in another order gathered)
    const float *px = x + from, *py = y + from, *pc = c + from, *ps = s + from;
    for (int j = 0; j < m; ++j) id[j] = robotAt(from + j);
    if (order != nullptr) {
      for (int j = 0; j < m; ++j) {
        const int i = id[j];
        rx[j] = x[i];
        ry[j] = y[i];
        rc[j] = c[i];
        rs[j] = s[i];
      }
      px = rx, py = ry, pc = rc, ps = rs;
    }
    // the rays' origins and directions, robot by robot, as castFan's
    laneGeometry(layout, m, id, px, py, pc, ps, ox, oy, dx, dy, ignore);
    // and their walks' starts (walkStart's, sixteen at a time)
    laneStarts(grid.cellSize(), 1.0f / grid.cellSize(), grid.nx(), grid.ny(), ox, oy, dx, dy, n,
               starts);
    // past the end: no ray (NaN origins hit nothing, the first cell keeps loads in bounds)
    for (int q = n; q < n + kLaneWalkPad; ++q) {
      ox[q] = oy[q] = std::numeric_limits<float>::quiet_NaN();
      dx[q] = dy[q] = 0;
      ignore[q] = RayGrid::kNoKey;
      cx[q] = cy[q] = 0;
      nextX[q] = nextY[q] = stepX[q] = stepY[q] = kInf;
    }
    laneWalk(lanes, stream, n, range, hits, promises.clearOrigins);
    // the walls up to each ray's nearest disc, and the readings (the rays the gate does not
    // clear in an arena without wall boxes go through castWalls here: its wall index, or the
    // march); in the given order, into the gathered readings first
    RayHit* readings = order != nullptr ? gathered : fanOf(robotAt(from));
    const int marched = laneFinish(walls, ox, oy, dx, dy, hits, tokenTypes, n, readings, march);
    for (int k = 0; k < marched; ++k) {
      const int q = march[k];
      const float wallT = castWalls(ox[q], oy[q], dx[q], dy[q], readings[q].distance);
      if (wallT >= 0) readings[q] = RayHit{wallT, HitKind::Wall, -1, -1};
    }
    if (order != nullptr) {
      // (a fan of the study's eight rays as one copy of fixed size, inlined: the call to
      // memmove a robot that std::copy makes was 2.3% of wander's 10,000-robot step)
      constexpr int kStudyRays = 8;
      for (int j = 0; j < m; ++j) {
        if (count == kStudyRays) {
          std::memcpy(fanOf(id[j]), gathered + j * kStudyRays, kStudyRays * sizeof(RayHit));
        } else {
          std::copy(gathered + j * count, gathered + (j + 1) * count, fanOf(id[j]));
        }
      }
    }
  }
}

}  // namespace swarmsim
