// selection.h — the roulette wheel on relative fitness (MODEL.md §7.4).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "swarmsim/rng.h"

namespace swarmsim::medea {

// weights rf - min(rf) + epsilon, in the order of RF
std::vector<double> rouletteWeights(std::span<const double> rf, double epsilon);

// an index into RF (non-empty) drawn with probability proportional to its weight; uniform
// when every rf is the same.
size_t rouletteSelect(std::span<const double> rf, double epsilon, Rng& rng);

}  // namespace swarmsim::medea
