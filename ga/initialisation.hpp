#pragma once
// The first population: the user's seed individuals (e.g. known gains) first,
// the rest drawn uniformly or by Latin hypercube in search coordinates, so a
// log gene is log-uniform and every integer of an integer gene equally likely.
#include <cstddef>
#include <string_view>
#include <vector>

#include "ga/gene.hpp"
#include "ga/random.hpp"

namespace sptune::ga {

enum class Initialisation { uniform, latin_hypercube };

std::string_view to_string(Initialisation method);
Initialisation initialisation_from_string(std::string_view name);  // throws ConfigError

// Throws ConfigError naming seed_individuals[i][j] when a seed has the wrong
// size, is not finite, lies outside its gene's bounds, or is not an integer
// for an integer gene.
void validate_seed_individuals(const SearchSpace& space, const std::vector<std::vector<double>>& seeds);

// `count` rows of space.size() values, row-major; seeds.size() <= count.
std::vector<double> initial_decisions(const SearchSpace& space, std::size_t count, Initialisation method,
                                      const std::vector<std::vector<double>>& seeds, Rng& rng);

}  // namespace sptune::ga
