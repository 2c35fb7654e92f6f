#include "ga/initialisation.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "ga/config_error.hpp"

namespace sptune::ga {

std::string_view to_string(Initialisation method) {
  return method == Initialisation::uniform ? "uniform" : "latin_hypercube";
}

Initialisation initialisation_from_string(std::string_view name) {
  for (auto m : {Initialisation::uniform, Initialisation::latin_hypercube})
    if (name == to_string(m)) return m;
  throw ConfigError("initialisation '" + std::string(name) + "': allowed values are uniform, latin_hypercube");
}

void validate_seed_individuals(const SearchSpace& space, const std::vector<std::vector<double>>& seeds) {
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const std::string where = "seed_individuals[" + std::to_string(i) + "]";
    if (seeds[i].size() != space.size())
      throw ConfigError(where + ": has " + std::to_string(seeds[i].size()) + " genes, the problem has " +
                        std::to_string(space.size()));
    for (std::size_t j = 0; j < space.size(); ++j) {
      const double v = seeds[i][j];
      const Gene& g = space.gene(j);
      const std::string at = where + "[" + std::to_string(j) + "] = " + format_number(v);
      if (!std::isfinite(v) || v < g.lower || v > g.upper)
        throw ConfigError(at + ": outside the gene's bounds [" + format_number(g.lower) + ", " +
                          format_number(g.upper) + "]");
      if (g.kind == GeneKind::integer && v != std::round(v)) throw ConfigError(at + ": integer gene needs an integer");
    }
  }
}

std::vector<double> initial_decisions(const SearchSpace& space, std::size_t count, Initialisation method,
                                      const std::vector<std::vector<double>>& seeds, Rng& rng) {
  const std::size_t n = space.size();
  std::vector<double> x(count * n);
  for (std::size_t i = 0; i < seeds.size(); ++i) std::copy(seeds[i].begin(), seeds[i].end(), x.begin() + i * n);
  const std::size_t first = seeds.size(), drawn = count - first;
  if (drawn == 0) return x;
  if (method == Initialisation::uniform) {
    for (std::size_t i = first; i < count; ++i)
      for (std::size_t j = 0; j < n; ++j)
        x[i * n + j] = space.decode(j, space.lower(j) + rng.uniform() * (space.upper(j) - space.lower(j)));
    return x;
  }
  // Latin hypercube: per gene, one draw in each of `drawn` equal strata, the
  // strata assigned to individuals by an independent shuffle.
  std::vector<std::size_t> strata(drawn);
  for (std::size_t j = 0; j < n; ++j) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    rng.shuffle(strata);
    const double width = (space.upper(j) - space.lower(j)) / static_cast<double>(drawn);
    for (std::size_t k = 0; k < drawn; ++k)
      x[(first + k) * n + j] =
          space.decode(j, space.lower(j) + (static_cast<double>(strata[k]) + rng.uniform()) * width);
  }
  return x;
}

}  // namespace sptune::ga
