// wall_boxes.cpp — the walls cut into boxes, and the slab test of a ray against them.
#include "spatial/wall_boxes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "simd/float4.h"
#include "simd/simd.h"

namespace swarmsim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

std::vector<WallBoxes::Box> WallBoxes::decompose(const std::vector<uint8_t>& walls, int width,
                                                 int height) {
  std::vector<Box> boxes;
  // the boxes still growing downwards, by the run [x0, x1) of their last row: their top row
  std::map<std::pair<int, int>, int> open;
  for (int y = 0; y <= height; ++y) {
    // this row's runs of wall pixels (none below the last row, which closes every box)
    std::map<std::pair<int, int>, int> next;
    for (int x = 0; y < height && x < width;) {
      if (walls[static_cast<size_t>(y) * width + x] == 0) {
        ++x;
        continue;
      }
      const int x0 = x;
      while (x < width && walls[static_cast<size_t>(y) * width + x] != 0) ++x;
      // a run the row above had too extends its box, another starts one
      const auto run = std::make_pair(x0, x);
      const auto above = open.find(run);
      next[run] = above != open.end() ? above->second : y;
      if (above != open.end()) open.erase(above);
    }
    // the boxes that did not go on end above this row
    for (const auto& [run, top] : open) {
      boxes.push_back({static_cast<float>(run.first), static_cast<float>(run.second),
                       static_cast<float>(top), static_cast<float>(y)});
    }
    open = std::move(next);
  }
  return boxes;
}

std::vector<WallBoxes::Box> WallBoxes::withOutside(const std::vector<uint8_t>& walls, int width,
                                                   int height) {
  std::vector<Box> boxes = decompose(walls, width, height);
  // the outside of the image is wall: left, right, above, below; a side needs no box when the
  // image's edge on that side is all wall, since a ray from the image meets that edge first
  // (a ray from outside the image is answered before the boxes)
  const auto edgeIsWall = [&](int x0, int y0, int dx, int dy, int n) {
    for (int i = 0; i < n; ++i) {
      if (walls[static_cast<size_t>(y0 + i * dy) * width + (x0 + i * dx)] == 0) return false;
    }
    return true;
  };
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  if (!edgeIsWall(0, 0, 0, 1, height)) boxes.push_back({-kFar, 0, -kFar, kFar});
  if (!edgeIsWall(width - 1, 0, 0, 1, height)) boxes.push_back({w, kFar, -kFar, kFar});
  if (!edgeIsWall(0, 0, 1, 0, width)) boxes.push_back({0, w, -kFar, 0});
  if (!edgeIsWall(0, height - 1, 1, 0, width)) boxes.push_back({0, w, h, kFar});
  return boxes;
}

WallBoxes::WallBoxes(const std::vector<Box>& boxes, int width, int height) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  width_ = w;
  height_ = h;
  if (static_cast<int>(boxes.size()) > kMaxBoxes) return;
  boxes_ = boxes;
  groups_ = groupsOf(boxes_);
}

std::vector<WallBoxes::Group> WallBoxes::groupsOf(const std::vector<Box>& boxes) {
  std::vector<Group> groups((boxes.size() + kLanes - 1) / kLanes, Group{});
  for (size_t i = 0; i < groups.size() * kLanes; ++i) {
    const Box b = i < boxes.size() ? boxes[i] : kUnused;
    Group& g = groups[i / kLanes];
    g.x0[i % kLanes] = b.x0;
    g.x1[i % kLanes] = b.x1;
    g.y0[i % kLanes] = b.y0;
    g.y1[i % kLanes] = b.y1;
  }
  return groups;
}

float WallBoxes::cast(float ox, float oy, float dx, float dy, float limit) const {
  // outside the image is wall
  if (!(ox >= 0 && oy >= 0 && ox < width_ && oy < height_)) return 0;
  const float nearest = nearestEntry(groups_.data(), groups_.size(), ox, oy, dx, dy);
  return nearest <= limit ? nearest : -1.0f;
}

float WallBoxes::nearestEntry(const Group* groups, size_t count, float ox, float oy, float dx,
                              float dy) {
  using simd::Float4, simd::Mask4, simd::select;
  // per axis: the edge crossed going in and the one going out (which depends on the sign of the
  // direction), each crossing (edge - origin) * (1 / direction) (crossing(), in wall_boxes.h);
  // along an axis the ray does not move on, the slab holds every t or none. Four boxes at a
  // time (SSE2, or the scalar build's plain loops: the same operations)
  const Mask4 pointsX = simd::maskAll(dx > 0), pointsY = simd::maskAll(dy > 0);
  const Mask4 stillX = simd::maskAll(dx == 0), stillY = simd::maskAll(dy == 0);
  const Float4 vox = simd::splat(ox), voy = simd::splat(oy);
  const Float4 perX = simd::splat(1.0f / dx), perY = simd::splat(1.0f / dy);
  const Float4 inf = simd::splat(kInf), minusInf = simd::splat(-kInf);
  const Float4 zero = simd::zero4();
  // the slab of one axis: where the ray is in it, [enter, leave)
  const auto slab = [&](Float4 lo, Float4 hi, Float4 o, Float4 per, Mask4 points, Mask4 still,
                        Float4& enter, Float4& leave) {
    const Float4 in = (select(points, lo, hi) - o) * per;
    const Float4 out = (select(points, hi, lo) - o) * per;
    const Mask4 inside = (lo <= o) & (o < hi);
    enter = select(still, select(inside, minusInf, inf), in);
    leave = select(still, inf, out);
  };
  Float4 least = inf;
  for (size_t k = 0; k < count; ++k) {
    const Group& g = groups[k];
    Float4 enterX, leaveX, enterY, leaveY;
    slab(simd::loadAligned(g.x0), simd::loadAligned(g.x1), vox, perX, pointsX, stillX, enterX,
         leaveX);
    slab(simd::loadAligned(g.y0), simd::loadAligned(g.y1), voy, perY, pointsY, stillY, enterY,
         leaveY);
    // in the box from the later entry (0 when the origin is in it) until the earlier exit
    const Float4 enter = simd::max(simd::max(enterX, enterY), zero);
    const Float4 leave = simd::min(leaveX, leaveY);
    least = simd::min(least, select(enter < leave, enter, inf));
  }
  return simd::minAcross(least);
}

float WallBoxes::leastField(int a0, int a1, int b0, int b1) const {
  // per box and axis the lattice coordinate of the range nearest to the box's edges (2 x0 and
  // 2 x1 in lattice units): the gap to the box is the larger of its edge minus the range's far
  // end, the range's near end minus its other edge, and 0
  const auto fa0 = static_cast<float>(a0), fa1 = static_cast<float>(a1);
  const auto fb0 = static_cast<float>(b0), fb1 = static_cast<float>(b1);
  float least = kInf;
  for (const Box& box : boxes_) {
    const float gx = std::max(std::max(2 * box.x0 - fa1, fa0 - 2 * box.x1), 0.0f);
    const float gy = std::max(std::max(2 * box.y0 - fb1, fb0 - 2 * box.y1), 0.0f);
    least = std::min(least, gx * gx + gy * gy);
  }
  // px = sqrt / 2, as field() gives it
  return static_cast<float>(std::sqrt(static_cast<double>(least)) * 0.5);
}

float WallBoxes::field(int a, int b) const {
  // the squared distance to each box in lattice units (whole numbers, exact in float: the
  // image's are below 2^24, and an outside box's far edges never count), the least of them
  float least = kInf;
#if SWARMSIM_SIMD_SSE2
  const __m128 va = _mm_set1_ps(static_cast<float>(a)), vb = _mm_set1_ps(static_cast<float>(b));
  const __m128 two = _mm_set1_ps(2.0f), zero = _mm_setzero_ps();
  __m128 leastLanes = _mm_set1_ps(kInf);
  for (const Group& g : groups_) {
    const __m128 gx = _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_mul_ps(two, _mm_load_ps(g.x0)), va),
                                            _mm_sub_ps(va, _mm_mul_ps(two, _mm_load_ps(g.x1)))),
                                 zero);
    const __m128 gy = _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_mul_ps(two, _mm_load_ps(g.y0)), vb),
                                            _mm_sub_ps(vb, _mm_mul_ps(two, _mm_load_ps(g.y1)))),
                                 zero);
    leastLanes = _mm_min_ps(leastLanes, _mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy)));
  }
  leastLanes =
      _mm_min_ps(leastLanes, _mm_shuffle_ps(leastLanes, leastLanes, _MM_SHUFFLE(1, 0, 3, 2)));
  leastLanes =
      _mm_min_ps(leastLanes, _mm_shuffle_ps(leastLanes, leastLanes, _MM_SHUFFLE(2, 3, 0, 1)));
  least = _mm_cvtss_f32(leastLanes);
#else
  const auto fa = static_cast<float>(a), fb = static_cast<float>(b);
  for (const Box& box : boxes_) {
    const float gx = std::max(std::max(2 * box.x0 - fa, fa - 2 * box.x1), 0.0f);
    const float gy = std::max(std::max(2 * box.y0 - fb, fb - 2 * box.y1), 0.0f);
    least = std::min(least, gx * gx + gy * gy);
  }
#endif
  // px = sqrt / 2, as the lattice holds it
  return static_cast<float>(std::sqrt(static_cast<double>(least)) * 0.5);
}

}  // namespace swarmsim
