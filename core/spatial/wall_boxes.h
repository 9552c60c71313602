// wall_boxes.h — an arena's walls as a few axis-aligned boxes: rays that need no march, and
// clearances that need no distance field.
//
// The wall pixels are cut into boxes of whole pixels (runs of a row merged with the same run of
// the rows below), and the outside of the image into up to four more (none on a side whose edge
// is all wall). A ray's first wall is then the
// nearest box it enters: per box the slab test, with each face crossing computed from the origin
// exactly as the pixel march computes it ((edge - origin) times the direction's inverse in
// float, crossing()), so the distance is the march's own. The two differ only where a ray passes
// exactly through a box's corner (a tie of two float crossings): the march counts the touch when it
// steps across x first, the boxes never. The distance field at a half-pixel lattice point (what
// Arena::clearance reads) is the lattice's own: the distance to the nearest box from the same whole
// squared distance in lattice units, so the same float, without reading the large lattice. The
// study's walled square is four boxes (its edges are wall); an arena that needs more than kMaxBoxes
// has none here: its rays go through a WallIndex of the same boxes (wall_index.h) and its
// clearances read the lattice.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swarmsim {

class WallBoxes {
 public:
  static constexpr int kMaxBoxes = 32;
  static constexpr int kLanes = 4;

  // a box of pixel squares: [x0, x1) x [y0, y1)
  struct Box {
    float x0, x1, y0, y1;
  };

  WallBoxes() = default;
  // the walls of a W x H image as withOutside() gives them (of its bitmap); kept only when
  // there are at most kMaxBoxes
  WallBoxes(const std::vector<Box>& boxes, int width, int height);

  // the arena is few enough boxes (else cast() must not be called)
  bool usable() const { return !groups_.empty(); }
  // the boxes (the outside's included); empty when not usable
  const std::vector<Box>& boxes() const { return boxes_; }
  // the distance along origin + t * (dx, dy) to the first wall box entered within LIMIT, or a
  // negative number when there is none; 0 from inside a wall
  float cast(float ox, float oy, float dx, float dy, float limit) const;
  // kLanes boxes as arrays of their edges (one cache line); unused lanes are empty boxes far
  // away (kUnused), which no ray enters
  struct alignas(64) Group {
    float x0[kLanes], x1[kLanes], y0[kLanes], y1[kLanes];
  };
  static constexpr float kFar = 1.0e6f;  // beyond any arena: the outside boxes' far edges
  static constexpr Box kUnused{kFar, kFar, kFar, kFar};
  // BOXES as groups (the last one filled with kUnused)
  static std::vector<Group> groupsOf(const std::vector<Box>& boxes);
  // the least entry of the ray from (OX, OY) along (DX, DY) into the boxes of COUNT groups
  // from GROUPS, +inf for none (0 from inside one): the slab test cast() runs, four boxes at a
  // time where the processor has SSE2
  static float nearestEntry(const Group* groups, size_t count, float ox, float oy, float dx,
                            float dy);
  // where a ray from O with direction inverse PER (1 / d) crosses the line at EDGE, along one
  // axis: (edge - o) * per, the one expression every wall test uses (the boxes, one ray or
  // sixteen at a time, and the march), so that they agree to the bit. (A product, not
  // (edge - o) / d: a ray then divides twice, not four times per box)
  static float crossing(float edge, float o, float per) { return (edge - o) * per; }
  // the distance field at the half-pixel lattice point (a/2, b/2), 0 <= a <= 2 width,
  // 0 <= b <= 2 height, as the arena's lattice holds it: px to the nearest wall square
  float field(int a, int b) const;
  // the least field over the lattice points (a, b) with A0 <= a <= A1, B0 <= b <= B1: the
  // same float as the least of field() over them (per box the nearest such point is found
  // axis by axis; the squared distances are whole numbers, exact in float)
  float leastField(int a0, int a1, int b0, int b1) const;

  // the walls of a W x H bitmap (row-major, nonzero = wall) as boxes of whole pixels
  static std::vector<Box> decompose(const std::vector<uint8_t>& walls, int width, int height);
  // those boxes, then the outside's (up to four, reaching kFar px beyond the image)
  static std::vector<Box> withOutside(const std::vector<uint8_t>& walls, int width, int height);

 private:
  std::vector<Box> boxes_;
  std::vector<Group> groups_;
  float width_ = 0, height_ = 0;  // the image's
};

}  // namespace swarmsim
