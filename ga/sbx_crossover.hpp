#pragma once
// Simulated binary crossover (Deb & Agrawal 1995) in the bounded form of Deb's
// NSGA-II reference code: with probability `probability` a pair is crossed;
// then each gene is crossed with probability 1/2, the spread factor's
// distribution is cut at the bounds (so children never leave them), and the
// two children are swapped with probability 1/2. Works in search coordinates
// (see SearchSpace), so log and integer genes need nothing special.
#include <span>

#include "ga/gene.hpp"
#include "ga/random.hpp"

namespace sptune::ga {

// Parents and children in the problem's coordinates; children must not alias parents.
void sbx_crossover(const SearchSpace& space, double probability, double eta, std::span<const double> parent1,
                   std::span<const double> parent2, std::span<double> child1, std::span<double> child2, Rng& rng);

}  // namespace sptune::ga
