// edit_distance.h — how far apart two key names are, for "did you mean" (internal).
#pragma once

#include <cstddef>
#include <string_view>

namespace swarmsim {

// the Damerau-Levenshtein distance (optimal string alignment: insertions, deletions,
// substitutions and swaps of two adjacent characters each cost 1), ignoring ASCII case
size_t editDistance(std::string_view a, std::string_view b);

}  // namespace swarmsim
