#pragma once
// Ranking and the elitist (mu+lambda) survival of NSGA-II. Parents and
// offspring are merged; whole fronts survive in rank order and the front that
// does not fit is cut by descending crowding distance. The survivors' rank and
// crowding are exactly what rank_population() would compute from scratch on
// the new population (the cut front's crowding is recomputed among its
// survivors), so the population alone — as a checkpoint stores it — fixes the
// next generation.
#include <cstddef>

#include "ga/non_dominated_sort.hpp"
#include "ga/population.hpp"

namespace sptune::ga {

// Crowding of one front; an invalid front (violation +inf, objectives maybe
// NaN) gets 0 everywhere, as its objectives mean nothing.
void assign_crowding(Population& population, const std::vector<std::size_t>& front);

// Rank and crowding of every individual, from scratch.
void rank_population(Population& population, NonDominatedSorter& sorter);

// Chooses survivors.size() individuals of `merged` into `survivors`, whose
// dimensions must match. `merged` gets its rank and crowding set on the way.
void elitist_survival(Population& merged, NonDominatedSorter& sorter, Population& survivors);

}  // namespace sptune::ga
