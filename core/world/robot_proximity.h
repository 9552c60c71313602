// robot_proximity.h — one robot against every other: does it overlap one (the move phase's
// question), and which are within a radius (a plugin's neighbours). Sixteen robots per AVX-512
// vector where the processor has it; for the swarms of the study (a hundred robots) that is
// cheaper than binning them in a grid.
#pragma once

#include <cstdint>

namespace swarmsim {

// swarms up to this size are tested robot against robot; larger ones through a grid
inline constexpr int kPairwiseRobots = 256;

// true when some robot j != I of the N at X, Y has (X[j] - X[I])^2 + (Y[j] - Y[I])^2 below
// MINDIST2 (each as dx * dx + dy * dy in float, exactly as the grid's test computes it)
bool overlapsAnyRobot(const float* x, const float* y, int n, int i, float minDist2);
// the same for every robot i with CHECK[i] != 0 at once, into OVERLAPS[i] (0 or 1; 0 for the
// others): each pair is tested once, its squared distance the same float both ways
void overlappingRobots(const float* x, const float* y, int n, float minDist2, const uint8_t* check,
                       uint8_t* overlaps);
// the robots j != I of the N at X, Y with (X[j] - X[I])^2 + (Y[j] - Y[I])^2 <= RADIUS2 (the
// same float operations), in ascending order into OUT (room for N); returns how many
int robotsWithin(const float* x, const float* y, int n, int i, float radius2, int32_t* out);
// robotsWithin of every robot at once, as bits: robot j is within RADIUS2 of robot i when bit
// j % 64 of ROWS[i * WORDS + j / 64] is set (WORDS >= (N + 63) / 64; every row's words are
// written). Each pair is tested once: its squared distance is the same float both ways, so the
// rows hold exactly robotsWithin's sets
void robotsWithinAll(const float* x, const float* y, int n, float radius2, int words,
                     uint64_t* rows);

}  // namespace swarmsim
