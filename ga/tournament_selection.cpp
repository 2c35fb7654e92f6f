#include "ga/tournament_selection.hpp"

#include <numeric>

namespace sptune::ga {

std::size_t crowded_tournament(const Population& population, std::size_t a, std::size_t b, Rng& rng) {
  if (population.rank[a] != population.rank[b]) return population.rank[a] < population.rank[b] ? a : b;
  if (population.crowding[a] != population.crowding[b])
    return population.crowding[a] > population.crowding[b] ? a : b;
  return rng.uniform() < 0.5 ? a : b;
}

std::vector<std::size_t> select_parents(const Population& population, std::size_t count, Rng& rng) {
  const std::size_t n = population.size();
  std::vector<std::size_t> order(n), parents;
  parents.reserve(count);
  std::size_t next = n;  // position in the current shuffle
  while (parents.size() < count) {
    if (next + 1 >= n) {
      std::iota(order.begin(), order.end(), std::size_t{0});
      rng.shuffle(order);
      next = 0;
    }
    parents.push_back(crowded_tournament(population, order[next], order[next + 1], rng));
    next += 2;
  }
  return parents;
}

}  // namespace sptune::ga
