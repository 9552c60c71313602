// relative_fitness.h — rf of SPEC 6.2 with the SPEC 12 defaults.
#pragma once

#include <span>

namespace swarmsim::medea {

// rf_i = (d_i - mean(sub)) / sd(sub) over sub = {d_i} + NEIGHBOURS (population sd);
// 0 when sd = 0 (in particular when every value in sub is the same)
double relativeFitness(double self, std::span<const double> neighbours);

}  // namespace swarmsim::medea
