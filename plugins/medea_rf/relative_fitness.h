// relative_fitness.h — rf of MODEL.md §7.2 with its default readings (§13).
#pragma once

#include <span>

namespace swarmsim::medea {

// the choices of MODEL.md §13, each a key: gRfIncludeSelf, gRfDeviation
struct RfOptions {
  bool includeSelf = true;  // sub = the robot and its active neighbours (else: neighbours only)
  bool sampleSd = false;    // population sd (else: sample sd, n - 1)
};

// rf_i = (d_i - mean(sub)) / sd(sub) over sub = {d_i} + NEIGHBOURS (by default);
// 0 when sd = 0 (in particular when every value in sub is the same) or undefined
double relativeFitness(double self, std::span<const double> neighbours, RfOptions options = {});

}  // namespace swarmsim::medea
