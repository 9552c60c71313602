// robot_proximity.h — which robots are within a radius of which: one robot against every
// other, or every pair at once (a plugin's neighbours; the move phase's close pairs). Sixteen
// robots per AVX-512 vector where the processor has it; for the swarms of the study (a
// hundred robots) that is cheaper than binning them in a grid.
#pragma once

#include <bit>
#include <cstdint>

namespace swarmsim {

// swarms up to this size are tested pair by pair; larger ones through a grid
inline constexpr int kPairwiseRobots = 256;

// the robots j != I of the N at X, Y with (X[j] - X[I])^2 + (Y[j] - Y[I])^2 <= RADIUS2 (the
// same float operations), in ascending order into OUT (room for N); returns how many
int robotsWithin(const float* x, const float* y, int n, int i, float radius2, int32_t* out);
// robotsWithin of every robot at once, as bits: robot j is within RADIUS2 of robot i when bit
// j % 64 of ROWS[i * WORDS + j / 64] is set (WORDS >= (N + 63) / 64; every row's words are
// written). Each pair is tested from both sides, its squared distance the same float both
// ways, so the rows hold exactly robotsWithin's sets
void robotsWithinAll(const float* x, const float* y, int n, float radius2, int words,
                     uint64_t* rows);
// of the N robots ID[k] at X[k], Y[k] (a run of a grid's cell), those other than SELF with
// (X[k] - PX)^2 + (Y[k] - PY)^2 <= RADIUS2, their ids in run order into OUT (room for N);
// returns how many
int robotsInRunWithin(const float* x, const float* y, const int32_t* id, int n, float px, float py,
                      float radius2, int32_t self, int32_t* out);
// F(j) for every robot j whose bit is set in the WORDS words of ROW (robotsWithinAll's), in
// ascending order (always inlined, F with it: it runs for every neighbour query)
template <class F>
[[gnu::always_inline]] inline void forEachRobotIn(const uint64_t* row, int words, F&& f) {
  for (int w = 0; w < words; ++w) {
    for (uint64_t bits = row[w]; bits != 0; bits &= bits - 1) {
      f(static_cast<int32_t>(w * 64 + std::countr_zero(bits)));
    }
  }
}

}  // namespace swarmsim
