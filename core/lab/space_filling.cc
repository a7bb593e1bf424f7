#include "core/lab/space_filling.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace slidelab {

std::vector<std::vector<double>> LatinHypercube(int points, int dims, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> within(0.0, 1.0);
  std::vector<std::vector<double>> design(points, std::vector<double>(dims));
  std::vector<int> strata(points);
  for (int d = 0; d < dims; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    std::shuffle(strata.begin(), strata.end(), random);
    for (int i = 0; i < points; ++i) design[i][d] = (strata[i] + within(random)) / points;
  }
  return design;
}

}  // namespace slidelab
