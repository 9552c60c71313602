// relative_fitness.cpp — relative fitness over a neighbourhood.
#include "relative_fitness.h"

#include <cmath>

namespace swarmsim::medea {

double relativeFitness(double self, std::span<const double> neighbours) {
  // all equal: the sd is 0 (the mean of equal values may be off by one ulp, so test directly)
  bool allEqual = true;
  double sum = self;
  for (double value : neighbours) {
    sum += value;
    allEqual = allEqual && value == self;
  }
  if (allEqual) return 0.0;
  // population mean and standard deviation of sub
  const double count = static_cast<double>(neighbours.size() + 1);
  const double mean = sum / count;
  double squares = (self - mean) * (self - mean);
  for (double value : neighbours) squares += (value - mean) * (value - mean);
  const double sd = std::sqrt(squares / count);
  if (sd == 0.0) return 0.0;
  return (self - mean) / sd;
}

}  // namespace swarmsim::medea
