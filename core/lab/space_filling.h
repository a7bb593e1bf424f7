#pragma once
// A Latin hypercube design on the unit cube (docs/lab-data.md, "Global stage"): each of `dims`
// coordinates takes each of `points` equal strata once, in a seeded random order, at a random place
// in its stratum. Deterministic for a seed (std::mt19937).

#include <cstdint>
#include <vector>

namespace slidelab {

std::vector<std::vector<double>> LatinHypercube(int points, int dims, std::uint32_t seed);

}  // namespace slidelab
