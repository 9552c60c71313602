// edit_distance.cpp — optimal string alignment distance between two names, case-insensitive.
#include "config/edit_distance.h"

#include <algorithm>
#include <string>
#include <vector>

#include "config/text.h"

namespace swarmsim {

size_t editDistance(std::string_view a, std::string_view b) {
  const std::string x = config_text::lowerCase(a);
  const std::string y = config_text::lowerCase(b);
  const size_t rows = x.size() + 1;
  const size_t cols = y.size() + 1;
  // d[i][j]: distance between the first i characters of x and the first j of y
  std::vector<size_t> d(rows * cols, 0);
  auto at = [&](size_t i, size_t j) -> size_t& { return d[i * cols + j]; };
  for (size_t i = 0; i < rows; ++i) at(i, 0) = i;
  for (size_t j = 0; j < cols; ++j) at(0, j) = j;
  for (size_t i = 1; i < rows; ++i) {
    for (size_t j = 1; j < cols; ++j) {
      const size_t substitution = x[i - 1] == y[j - 1] ? 0 : 1;
      size_t best = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + substitution});
      // two adjacent characters swapped
      if (i > 1 && j > 1 && x[i - 1] == y[j - 2] && x[i - 2] == y[j - 1]) {
        best = std::min(best, at(i - 2, j - 2) + 1);
      }
      at(i, j) = best;
    }
  }
  return at(rows - 1, cols - 1);
}

}  // namespace swarmsim
