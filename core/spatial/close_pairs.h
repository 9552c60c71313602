// close_pairs.h — the pairs of robots that can touch before the list is made again (a Verlet
// list), for the move phase.
//
// The list holds every pair whose centres were within reach + 2 * skin + 1 px of each other
// where the robots were when it was made (their anchors). While every position the move tests
// (where a robot was, where it would go) lies within `skin` of its anchor, any two robots
// closer than `reach` are on the list: the move then tests a robot's few partners instead of
// every other robot, with the same float operations on each pair, so the same moves. The
// 1 px spare covers the rounding of the squared distances (below 1e-3 px in a 1024 px arena,
// 1e-2 px in a 10240 px one). A swarm of up to kPairwiseRobots makes it by testing every pair
// (sixteen per AVX-512 vector), a larger one through cells of the listed distance.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace swarmsim {

class ClosePairs {
 public:
  struct Pair {
    int32_t i, j;  // i < j
  };

  // REACH: the distance below which two robots touch (2 r); SKIN: how far a robot may stray
  // from its anchor before the list is made again (more than a step's travel)
  ClosePairs(float reach, float skin) : reach_(reach), skin_(skin) {}

  // keeps the list when every robot's positions X, Y and OLDX, OLDY (N robots) lie within the
  // skin of its anchor, else makes it anew with X, Y as the anchors (OLD within a step of X).
  // Returns true when it was made anew
  bool update(const float* x, const float* y, const float* oldX, const float* oldY, int n);

  // every listed pair once, i < j, in ascending (i, j)
  std::span<const Pair> pairs() const { return pairs_; }
  // robot I's partners, ascending
  std::span<const int32_t> partners(int i) const {
    return {partners_.data() + start_[static_cast<size_t>(i)],
            partners_.data() + start_[static_cast<size_t>(i) + 1]};
  }
  float skin() const { return skin_; }

 private:
  void make(const float* x, const float* y, int n);
  // make() of a swarm over kPairwiseRobots: the pairs found through cells, not every pair
  // tested (the same pairs)
  void makeFromCells(const float* x, const float* y, int n);

  float reach_, skin_;
  std::vector<float> anchorX_, anchorY_;
  std::vector<Pair> pairs_;
  std::vector<int32_t> start_, partners_;  // robot i's partners: [start_[i], start_[i + 1])
  std::vector<uint64_t> rows_;             // robotsWithinAll's bits, kept to avoid allocating
  // a large swarm's cells: robot ids in cell order, cell c's [cellStart_[c], cellStart_[c + 1])
  std::vector<int32_t> binned_, cellStart_, cellNext_, cellOf_;
};

}  // namespace swarmsim
