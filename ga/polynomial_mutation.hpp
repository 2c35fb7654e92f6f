#pragma once
// Polynomial mutation (Deb & Goyal 1996) in the bounded form of Deb's NSGA-II
// reference code: each gene mutates with probability `probability`; the
// perturbation's distribution (index eta) is scaled to the distance to each
// bound, so the child stays inside. Acts in search coordinates (SearchSpace).
#include <span>

#include "ga/gene.hpp"
#include "ga/random.hpp"

namespace sptune::ga {

void polynomial_mutation(const SearchSpace& space, double probability, double eta, std::span<double> x, Rng& rng);

}  // namespace sptune::ga
