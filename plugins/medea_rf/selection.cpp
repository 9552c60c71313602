// selection.cpp — roulette wheel selection.
#include "selection.h"

#include <algorithm>
#include <stdexcept>

namespace swarmsim::medea {

std::vector<double> rouletteWeights(std::span<const double> rf, double epsilon) {
  std::vector<double> weights(rf.size());
  if (rf.empty()) return weights;
  const double lowest = *std::min_element(rf.begin(), rf.end());
  for (size_t i = 0; i < rf.size(); ++i) weights[i] = rf[i] - lowest + epsilon;
  return weights;
}

size_t rouletteSelect(std::span<const double> rf, double epsilon, Rng& rng) {
  if (rf.empty()) throw std::invalid_argument("rouletteSelect: no candidates");
  // all equal: uniform (also covers epsilon = 0, where every weight would be 0)
  const auto [lowest, highest] = std::minmax_element(rf.begin(), rf.end());
  if (*lowest == *highest) return static_cast<size_t>(rng.below(rf.size()));
  // spin: the first candidate whose cumulative weight passes the draw
  double total = 0.0;
  for (double value : rf) total += value - *lowest + epsilon;
  const double target = rng.uniform() * total;
  double cumulative = 0.0;
  for (size_t i = 0; i < rf.size(); ++i) {
    cumulative += rf[i] - *lowest + epsilon;
    if (target < cumulative) return i;
  }
  return rf.size() - 1;  // rounding at the very top of the wheel
}

}  // namespace swarmsim::medea
