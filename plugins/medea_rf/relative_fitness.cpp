// relative_fitness.cpp — relative fitness over a neighbourhood.
#include "relative_fitness.h"

#include <cmath>

namespace swarmsim::medea {

double relativeFitness(double self, std::span<const double> neighbours, RfOptions options) {
  // sub: the neighbours, and the robot itself unless told otherwise
  const size_t n = neighbours.size() + (options.includeSelf ? 1 : 0);
  const size_t dof = options.sampleSd ? n - 1 : n;
  if (n == 0 || dof == 0) return 0.0;
  // all equal: the sd is 0 (the mean of equal values may be off by one ulp, so test directly)
  const double first = options.includeSelf ? self : neighbours[0];
  bool allEqual = true;
  double sum = options.includeSelf ? self : 0.0;
  for (double value : neighbours) {
    sum += value;
    allEqual = allEqual && value == first;
  }
  if (allEqual) return 0.0;
  // mean and standard deviation of sub
  const double mean = sum / static_cast<double>(n);
  double squares = options.includeSelf ? (self - mean) * (self - mean) : 0.0;
  for (double value : neighbours) squares += (value - mean) * (value - mean);
  const double sd = std::sqrt(squares / static_cast<double>(dof));
  if (sd == 0.0) return 0.0;
  return (self - mean) / sd;
}

}  // namespace swarmsim::medea
