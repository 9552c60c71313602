// robot_overlap.h — does a robot overlap any other: the move phase's question, answered by
// testing every robot (sixteen per AVX-512 vector, where the processor has it). For the
// swarms of the study (a hundred robots) that is cheaper than binning them in a grid.
#pragma once

namespace swarmsim {

// swarms up to this size are tested robot against robot; larger ones through a grid
inline constexpr int kPairwiseOverlapRobots = 256;

// true when some robot j != I of the N at X, Y has (X[j] - X[I])^2 + (Y[j] - Y[I])^2 below
// MINDIST2 (each as dx * dx + dy * dy in float, exactly as the grid's test computes it)
bool overlapsAnyRobot(const float* x, const float* y, int n, int i, float minDist2);

}  // namespace swarmsim
