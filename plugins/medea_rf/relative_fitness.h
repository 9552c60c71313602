// relative_fitness.h — rf of SPEC 6.2 with the SPEC 12 defaults.
#pragma once

#include <span>

namespace swarmsim::medea {

// the SPEC 12 choices, each a key: gRfIncludeSelf, gRfDeviation
struct RfOptions {
  bool includeSelf = true;  // sub = the robot and its active neighbours (else: neighbours only)
  bool sampleSd = false;    // population sd (else: sample sd, n - 1)
};

// rf_i = (d_i - mean(sub)) / sd(sub) over sub = {d_i} + NEIGHBOURS (by default);
// 0 when sd = 0 (in particular when every value in sub is the same) or undefined
double relativeFitness(double self, std::span<const double> neighbours, RfOptions options = {});

}  // namespace swarmsim::medea
