#include "ga/nsga2_options.hpp"

#include <cmath>

#include "ga/config_error.hpp"
#include "ga/gene.hpp"
#include "ga/problem.hpp"

namespace sptune::ga {
namespace {

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok) throw ConfigError(field + " = " + format_number(value) + ": " + allowed);
}

}  // namespace

Nsga2Options Nsga2Options::thesis(double mutation_probability, std::size_t generations) {
  Nsga2Options o;
  o.population = 20;
  o.crossover_probability = 0.8;
  o.mutation_probability = mutation_probability;
  o.termination.max_generations = generations;
  return o;
}

double Nsga2Options::mutation_probability_for(std::size_t genes) const {
  return mutation_probability ? *mutation_probability : 1.0 / static_cast<double>(genes);
}

void Nsga2Options::validate(const Problem& problem) const {
  const auto pop = static_cast<double>(population);
  require(population >= 4 && population % 2 == 0, "population", pop,
          "must be an even number >= 4 (parents are paired for crossover)");
  require(crossover_probability >= 0.0 && crossover_probability <= 1.0, "crossover_probability",
          crossover_probability, "allowed range [0, 1]");
  require(eta_c >= 0.0 && std::isfinite(eta_c), "eta_c", eta_c, "allowed range [0, inf)");
  if (mutation_probability)
    require(*mutation_probability >= 0.0 && *mutation_probability <= 1.0, "mutation_probability",
            *mutation_probability, "allowed range [0, 1]");
  require(eta_m >= 0.0 && std::isfinite(eta_m), "eta_m", eta_m, "allowed range [0, inf)");

  const Termination& t = termination;
  require(t.max_wall_seconds >= 0.0 && std::isfinite(t.max_wall_seconds), "termination.max_wall_seconds",
          t.max_wall_seconds, "allowed range [0, inf), 0 = no limit");
  require(t.stagnation_tolerance >= 0.0 && std::isfinite(t.stagnation_tolerance), "termination.stagnation_tolerance",
          t.stagnation_tolerance, "allowed range [0, inf)");
  require(t.max_evaluations == 0 || t.max_evaluations >= population, "termination.max_evaluations",
          static_cast<double>(t.max_evaluations), "must be 0 (no limit) or >= population (" +
          std::to_string(population) + ")");
  if (t.max_generations == 0 && t.max_evaluations == 0 && t.max_wall_seconds == 0.0 && t.stagnation_generations == 0)
    throw ConfigError("termination: every criterion is 0 (off); set max_generations, max_evaluations, "
                      "max_wall_seconds or stagnation_generations");

  validate_genes(problem.genes());
  const std::size_t m = problem.num_objectives();
  if (m == 0) throw ConfigError("problem '" + problem.name() + "': num_objectives = 0, need >= 1");
  if (!reference_point.empty()) {
    if (reference_point.size() != m)
      throw ConfigError("reference_point: has " + std::to_string(reference_point.size()) +
                        " values, the problem has " + std::to_string(m) + " objectives");
    for (std::size_t j = 0; j < m; ++j)
      require(std::isfinite(reference_point[j]), "reference_point[" + std::to_string(j) + "]", reference_point[j],
              "must be finite");
  }
  if (t.stagnation_generations > 0 && reference_point.empty())
    throw ConfigError("termination.stagnation_generations = " + std::to_string(t.stagnation_generations) +
                      ": hypervolume stagnation needs a reference_point");
  if (seed_individuals.size() > population)
    throw ConfigError("seed_individuals: " + std::to_string(seed_individuals.size()) +
                      " seeds, at most population (" + std::to_string(population) + ") allowed");
  validate_seed_individuals(SearchSpace(problem.genes()), seed_individuals);
}

}  // namespace sptune::ga
