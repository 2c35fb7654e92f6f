#pragma once
// NSGA-II (Deb, Pratap, Agarwal & Meyarivan 2002) with constraint-domination
// (Deb 2000). One generation: binary crowded tournaments pick parents, SBX and
// polynomial mutation make as many children, the Evaluator evaluates them as
// one batch, and elitist survival keeps the best half of parents + children.
//
// Determinism: all randomness comes from one Rng on the calling thread, and
// each evaluation's seed is evaluation_seed(options.seed, generation, index),
// fixed before dispatch. So the result is a function of (problem, options)
// alone — the same for any evaluator, thread count or process count — and a
// run resumed from a checkpoint ends exactly where the uninterrupted run does.
#include "ga/evaluator.hpp"
#include "ga/nsga2_options.hpp"
#include "ga/nsga2_summary.hpp"
#include "ga/population.hpp"
#include "ga/problem.hpp"

namespace sptune::ga {

struct Nsga2Result {
  Population population;  // the last generation, ranked; front() is the answer
  Nsga2Summary summary;
};

// Throws ConfigError for bad options, bounds, seeds or a mismatched checkpoint;
// exceptions from the problem propagate.
Nsga2Result run_nsga2(const Problem& problem, Evaluator& evaluator, const Nsga2Options& options);

}  // namespace sptune::ga
