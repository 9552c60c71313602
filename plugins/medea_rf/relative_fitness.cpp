// relative_fitness.cpp — relative fitness over a neighbourhood, one robot or many at once.
#include "relative_fitness.h"

#include <algorithm>
#include <cmath>

#include "simd/vector.h"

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

using simd::Double8;

SWARMSIM_CLONES_AVX512_AVX2 void relativeFitnessBatch(const double* self, const double* size,
                                                      const int32_t* base, size_t groups,
                                                      const double* heard, RfOptions options,
                                                      double* rf) {
  static_assert(sizeof(Double8) == kRfLanes * sizeof(double));
  const Double8 zero = {}, one = zero + 1.0;
  for (size_t group = 0; group < groups; ++group) {
    // the group's robots, one to a lane; its neighbours' values, row j holding each one's j-th
    Double8 own, count;
    simd::loadVector(self + kRfLanes * group, own);
    simd::loadVector(size + kRfLanes * group, count);
    const double* rows = heard + base[group];
    const int64_t depth = (base[group + 1] - base[group]) / kRfLanes;
    // sum and all-equal, each lane's values in order
    Double8 first0 = zero;
    if (depth > 0) simd::loadVector(rows, first0);
    const Double8 first = options.includeSelf ? own : first0;
    Double8 sum = options.includeSelf ? own : zero;
    Double8 differs = zero;  // how many values are not the first
    Double8 j = zero;
    for (int64_t row = 0; row < depth; ++row, j += one) {
      Double8 v;
      simd::loadVector(rows + kRfLanes * row, v);
      const auto in = j < count;
      sum = in ? sum + v : sum;
      // (one comparison per selection: GCC builds a mask made of two lane by lane)
      differs = in ? differs + (v == first ? zero : one) : differs;
    }
    // mean and sd (a lane without a sub comes out as anything: its rf is 0 below)
    const Double8 n = options.includeSelf ? count + one : count;
    const Double8 dof = options.sampleSd ? n - one : n;
    const Double8 mean = sum / n;
    Double8 squares = options.includeSelf ? (own - mean) * (own - mean) : zero;
    j = zero;
    for (int64_t row = 0; row < depth; ++row, j += one) {
      Double8 v;
      simd::loadVector(rows + kRfLanes * row, v);
      squares = j < count ? squares + (v - mean) * (v - mean) : squares;
    }
    const Double8 variance = squares / dof;
    Double8 sd;
    for (int l = 0; l < kRfLanes; ++l) sd[l] = std::sqrt(variance[l]);
    // 0 without a sub, without a deviation, when all are equal or when the sd is 0
    Double8 value = (own - mean) / sd;
    value = sd == zero ? zero : value;
    value = differs == zero ? zero : value;
    value = dof == zero ? zero : value;
    value = n == zero ? zero : value;
    simd::storeVector(value, rf + kRfLanes * group);
  }
}

}  // namespace swarmsim::medea
