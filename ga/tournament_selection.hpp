#pragma once
// Binary tournament on the crowded-comparison operator (Deb et al. 2002):
// lower rank wins, then larger crowding distance, then a fair coin. As in
// Deb's reference code, contestants are drawn without replacement from two
// shuffles of the population, so every individual plays exactly two
// tournaments per generation.
#include <cstddef>
#include <vector>

#include "ga/population.hpp"
#include "ga/random.hpp"

namespace sptune::ga {

std::size_t crowded_tournament(const Population& population, std::size_t a, std::size_t b, Rng& rng);

// `count` parent indices (count even, population size even and >= 2).
std::vector<std::size_t> select_parents(const Population& population, std::size_t count, Rng& rng);

}  // namespace sptune::ga
