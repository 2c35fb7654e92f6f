#pragma once
// Everything a caller sets for one NSGA-II run, defaults written once here.
// validate() names the bad field and its allowed range (ConfigError).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ga/initialisation.hpp"
#include "ga/nsga2_summary.hpp"

namespace sptune::ga {

class Problem;

// A run stops at the first criterion met, checked between generations.
// 0 switches a criterion off; at least one must be on.
struct Termination {
  std::size_t max_generations = 250;  // offspring generations after the initial population
  std::size_t max_evaluations = 0;    // no generation starts that would exceed it
  double max_wall_seconds = 0.0;      // summed over resumed runs
  // Stop when the best hypervolume of the last `stagnation_generations`
  // generations beats the best before them by no more than
  // stagnation_tolerance x that best (needs a reference point).
  std::size_t stagnation_generations = 0;
  double stagnation_tolerance = 1e-6;
};

struct Nsga2Options {
  std::size_t population = 100;        // even, >= 4 (parents are paired)
  double crossover_probability = 0.9;  // per pair of parents
  double eta_c = 20.0;                 // SBX distribution index
  std::optional<double> mutation_probability;  // per gene; default 1/n
  double eta_m = 20.0;                 // polynomial mutation distribution index
  std::uint64_t seed = 1;

  Initialisation initialisation = Initialisation::uniform;
  // Individuals placed first in the initial population (e.g. known gains),
  // in the problem's coordinates; at most `population` of them.
  std::vector<std::vector<double>> seed_individuals;

  Termination termination;

  // For the hypervolume history and stagnation; empty = no hypervolume.
  std::vector<double> reference_point;

  // Written after every generation (temp file + rename) when not empty.
  std::string checkpoint_path;
  // Read at the start when not empty: the run continues from that generation.
  std::string resume_from;

  // Checked between generations; when it reads true the run writes its
  // checkpoint and returns with TerminationReason::stopped_by_user.
  const std::atomic<bool>* stop_flag = nullptr;
  // Called on the master thread after every generation (including 0).
  std::function<void(const GenerationRecord&)> on_generation;

  // The thesis setting: population 20, crossover 0.8, mutation 0.01 or 0.2
  // per gene, 20 or 100 generations.
  static Nsga2Options thesis(double mutation_probability = 0.01, std::size_t generations = 100);

  double mutation_probability_for(std::size_t genes) const;
  // Throws ConfigError naming the field; checks problem-dependent parts too.
  void validate(const Problem& problem) const;
};

}  // namespace sptune::ga
