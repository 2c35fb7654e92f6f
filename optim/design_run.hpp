#pragma once
// A whole design run: NSGA-II over the design problem, the chosen point of
// the final front (knee or preference), and its optional NLopt refinement.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ga/nsga2.hpp"
#include "optim/design_problem.hpp"
#include "optim/front_choice.hpp"
#include "optim/refinement.hpp"

namespace sptune {

struct DesignRunOptions {
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  ga::Evaluator* evaluator = nullptr;  // e.g. the MPI farm; null: OpenMP with `threads`
  std::string checkpoint_path;
  std::string resume_from;
  const std::atomic<bool>* stop_flag = nullptr;
  std::function<void(const ga::GenerationRecord&)> on_generation;
};

struct DesignResult {
  ga::Nsga2Result ga;
  std::vector<double> reference_point;  // empty: no hypervolume
  std::string reference_source;         // where it came from, or why there is none
  std::vector<std::size_t> front;       // feasible first-front rows of ga.population
  FrontScale scale;                     // the front's normalisation (choice and refinement)
  std::size_t chosen = 0;               // row of the chosen point
  CandidateResult chosen_result;        // its full record (re-simulated)
  std::optional<RefineResult> refined;
  std::vector<double> final_x;          // refined when that improved, else the chosen point
  CandidateResult final_result;
  std::vector<double> weights;          // of the choice and the scalarisation
  // The refinement found a design that replaced the GA's (final_x is it).
  bool refinement_kept() const { return refined && refined->improved; }
};

// Throws InputError / ga::ConfigError on bad settings, InputError naming the
// file for a checkpoint that cannot be resumed; the result has an empty front
// when no candidate was feasible.
DesignResult run_design(const DesignProblem& problem, const DesignRunOptions& options);

}  // namespace sptune
