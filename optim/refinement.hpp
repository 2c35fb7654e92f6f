#pragma once
// Local refinement of the chosen design with NLopt (BOBYQA or COBYLA, bounds
// kept): minimise the achievement scalarisation
//   s(f) = max_i w_i u_i + 1e-3 sum_i w_i u_i,  u_i = (f_i - ideal_i)/(nadir_i - ideal_i),
// around the chosen point, plus penalties for constraint violation and for
// any weighted objective worse than at the start. The refined design
// replaces the GA's only when it is feasible, no objective of positive
// weight is worse than the GA's point, and its s is lower (kRefinementRule);
// both are reported.
#include <optional>
#include <string>
#include <vector>

#include "optim/design_problem.hpp"
#include "optim/front_choice.hpp"

namespace sptune {

// The rule above in words, for gains.json and the console.
inline constexpr const char* kRefinementRule =
    "kept only when feasible, no objective of positive weight worse than the GA's point, and the scalarisation lower";

struct RefineResult {
  std::vector<double> x;  // best gene vector found (the start if nothing better)
  CandidateResult result;
  bool improved = false;
  int evaluations = 0;
  std::string status;  // NLopt's result code, or why it stopped
  double scalar_before = 0.0, scalar_after = 0.0;
};

double achievement(const FrontScale& scale, const std::vector<double>& weights, const std::vector<double>& objectives,
                   double violation);
double achievement(const FrontScale& scale, const std::vector<double>& weights, const CandidateResult& r);

// Where the refinement starts and how it scores; the algorithm and its
// evaluation budget are the scenario's (DesignSpec::refine).
struct RefineOptions {
  std::vector<double> start;                    // gene vector to start from (the point chosen on the front)
  std::optional<CandidateResult> start_result;  // its evaluation; nullopt: evaluated first
  FrontScale scale;                             // ideal_i and nadir_i of s(f)
  std::vector<double> weights;                  // w_i, one per objective; empty: 1 each
  // Throws InputError naming the field that does not fit `problem`.
  void validate(const DesignProblem& problem) const;
};

RefineResult refine_design(const DesignProblem& problem, const RefineOptions& options, ClosedLoopSimulator& sim);

}  // namespace sptune
