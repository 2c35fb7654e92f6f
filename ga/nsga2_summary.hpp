#pragma once
// What a run reports besides its population: why it stopped, the counters,
// the time split between evaluation and the engine, and one record per
// generation (also passed to the per-generation callback).
#include <cstddef>
#include <string_view>
#include <vector>

namespace sptune::ga {

enum class TerminationReason { max_generations, max_evaluations, max_wall_time, hypervolume_stagnation, stopped_by_user };

std::string_view to_string(TerminationReason reason);

struct GenerationRecord {
  std::size_t generation = 0;   // 0 = the initial population
  std::size_t evaluations = 0;  // cumulative
  double hypervolume = 0.0;     // of the feasible first front; NaN without a reference point
  std::size_t front_size = 0;   // feasible first-front individuals
  double wall_seconds = 0.0;    // cumulative, including evaluation
  double engine_seconds = 0.0;  // cumulative, wall minus evaluation
  // Per objective, the least over the feasible first front (empty without one):
  // what a progress line shows.
  std::vector<double> best_objectives;

  bool operator==(const GenerationRecord&) const = default;
};

struct Nsga2Summary {
  TerminationReason reason = TerminationReason::max_generations;
  std::size_t generations = 0;  // the last completed generation
  std::size_t evaluations = 0;
  // Evaluations that returned a non-finite objective or constraint; each was
  // treated as infeasible (violation +inf). Non-zero deserves a warning.
  std::size_t non_finite_evaluations = 0;
  double mutation_probability = 0.0;  // as used (1/n by default)
  double wall_seconds = 0.0;
  double evaluation_seconds = 0.0;
  double engine_seconds = 0.0;  // wall - evaluation
  std::size_t resumed_from_generation = 0;  // 0 when not resumed
  bool resumed = false;
  std::vector<GenerationRecord> history;
};

}  // namespace sptune::ga
