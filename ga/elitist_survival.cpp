#include "ga/elitist_survival.hpp"

#include <algorithm>
#include <cmath>

#include "ga/crowding_distance.hpp"

namespace sptune::ga {

void assign_crowding(Population& population, const std::vector<std::size_t>& front) {
  if (front.empty()) return;
  if (std::isinf(population.violation[front.front()])) {
    for (std::size_t i : front) population.crowding[i] = 0.0;
    return;
  }
  crowding_distance(population.objectives, population.num_objectives, front, population.crowding);
}

void rank_population(Population& population, NonDominatedSorter& sorter) {
  const Fronts& fronts = sorter.sort(population.objectives, population.num_objectives, population.violation,
                                     population.rank);
  for (const auto& front : fronts) assign_crowding(population, front);
}

void elitist_survival(Population& merged, NonDominatedSorter& sorter, Population& survivors) {
  const Fronts& fronts = sorter.sort(merged.objectives, merged.num_objectives, merged.violation, merged.rank);
  const std::size_t target = survivors.size();
  std::size_t filled = 0;
  for (const auto& front : fronts) {
    if (filled == target) break;
    assign_crowding(merged, front);
    if (filled + front.size() <= target) {
      for (std::size_t i : front) survivors.copy_row(filled++, merged, i);
      continue;
    }
    std::vector<std::size_t> cut = front;
    std::sort(cut.begin(), cut.end(), [&](std::size_t a, std::size_t b) {
      return merged.crowding[a] > merged.crowding[b] || (merged.crowding[a] == merged.crowding[b] && a < b);
    });
    cut.resize(target - filled);
    std::vector<std::size_t> kept;
    for (std::size_t i : cut) {
      kept.push_back(filled);
      survivors.copy_row(filled++, merged, i);
    }
    assign_crowding(survivors, kept);
  }
}

}  // namespace sptune::ga
