#pragma once
// Local refinement of the chosen design with NLopt (BOBYQA or COBYLA, bounds
// kept): minimise the achievement scalarisation
//   s(f) = max_i w_i u_i + 1e-3 sum_i w_i u_i,  u_i = (f_i - ideal_i)/(nadir_i - ideal_i),
// around the chosen point, plus a penalty for constraint violation. The
// refined design replaces the GA's only when its s is lower and it is
// feasible; both are reported.
#include <string>
#include <vector>

#include "optim/design_problem.hpp"
#include "optim/front_choice.hpp"

namespace sptune {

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

RefineResult refine_design(const DesignProblem& problem, const std::vector<double>& start,
                           const CandidateResult& start_result, const FrontScale& scale,
                           const std::vector<double>& weights, ClosedLoopSimulator& sim);

}  // namespace sptune
