// relative_fitness.h — rf of MODEL.md §7.2 with its default readings (§13).
#pragma once

#include <cstdint>
#include <span>

namespace swarmsim::medea {

// the choices of MODEL.md §13, each a key: gRfIncludeSelf, gRfDeviation
struct RfOptions {
  bool includeSelf = true;  // sub = the robot and its active neighbours (else: neighbours only)
  bool sampleSd = false;    // population sd (else: sample sd, n - 1)
};

// rf_i = (d_i - mean(sub)) / sd(sub) over sub = {d_i} + NEIGHBOURS (by default);
// 0 when sd = 0 (in particular when every value in sub is the same) or undefined.
// The reference: the swarm's step uses relativeFitnessBatch, which gives the same bits
double relativeFitness(double self, std::span<const double> neighbours, RfOptions options = {});

// how relativeFitnessBatch takes its robots: in groups of eight, one robot to a lane
inline constexpr int kRfLanes = 8;

// the rf of GROUPS x kRfLanes robots at once, into RF: robot k = 8g + l (group g, lane l) has
// its own value SELF[k] and SIZE[k] neighbours (a whole number, as a double; 0: a lane
// without a robot, whose rf is 0), neighbour j's value at HEARD[BASE[g] + 8j + l] (BASE has
// one more entry than the groups: group g's values end at BASE[g + 1]). Each robot's sums are
// taken in relativeFitness's order, eight robots side by side (one robot's chain of additions
// does not wait for the last one's): the same bits as relativeFitness robot by robot
void relativeFitnessBatch(const double* self, const double* size, const int32_t* base,
                          size_t groups, const double* heard, RfOptions options, double* rf);

}  // namespace swarmsim::medea
