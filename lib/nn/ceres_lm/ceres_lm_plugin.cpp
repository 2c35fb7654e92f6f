// The Levenberg-Marquardt plugin (lib/nn/lm_plugin_abi.h) over Ceres Solver:
// one residual block per caller block against the one parameter vector,
// trust-region Levenberg-Marquardt on dense normal equations, one thread
// (the normal equations are one dense product; one thread keeps the result
// independent of the machine's thread count).
#include <ceres/ceres.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "lib/nn/lm_plugin_abi.h"

namespace {

class Block final : public ceres::CostFunction {
 public:
  Block(const sptune_lm_problem& p, int block) : problem_(p), block_(block) {
    set_num_residuals(p.block_residuals[block]);
    mutable_parameter_block_sizes()->push_back(p.num_parameters);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    return problem_.evaluate(problem_.context, block_, parameters[0], residuals,
                             jacobians != nullptr ? jacobians[0] : nullptr) == 0;
  }

 private:
  const sptune_lm_problem& problem_;
  int block_;
};

class Iterations final : public ceres::IterationCallback {
 public:
  explicit Iterations(const sptune_lm_problem& p) : problem_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (problem_.iteration) problem_.iteration(problem_.context, s.iteration, s.cost);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const sptune_lm_problem& problem_;
};

void say(sptune_lm_summary* summary, const std::string& text) {
  std::snprintf(summary->message, sizeof summary->message, "%s", text.c_str());
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int sptune_lm_minimise_v1(const sptune_lm_problem* problem,
                                                                         const sptune_lm_options* options,
                                                                         double* parameters,
                                                                         sptune_lm_summary* summary) {
  *summary = sptune_lm_summary{};
  try {
    ceres::Problem ceres_problem;  // owns the cost functions, not the parameters
    for (int b = 0; b < problem->num_blocks; ++b)
      ceres_problem.AddResidualBlock(new Block(*problem, b), nullptr, parameters);
    ceres::Solver::Options o;
    o.minimizer_type = ceres::TRUST_REGION;
    o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    o.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
    o.max_num_iterations = std::max(0, options->max_iterations);
    o.num_threads = 1;
    o.function_tolerance = 1e-15;
    o.gradient_tolerance = 1e-15;
    o.parameter_tolerance = 1e-15;
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    Iterations iterations(*problem);
    o.callbacks.push_back(&iterations);
    ceres::Solver::Summary s;
    ceres::Solve(o, &ceres_problem, &s);
    summary->initial_cost = s.initial_cost;
    summary->final_cost = s.final_cost;
    summary->iterations = s.iterations.empty() ? 0 : s.iterations.back().iteration;
    summary->termination = s.termination_type == ceres::CONVERGENCE      ? SPTUNE_LM_CONVERGED
                           : s.termination_type == ceres::NO_CONVERGENCE ? SPTUNE_LM_BUDGET
                                                                         : SPTUNE_LM_FAILURE;
    say(summary, s.message);
    return summary->termination == SPTUNE_LM_FAILURE ? 1 : 0;
  } catch (const std::exception& e) {
    summary->termination = SPTUNE_LM_FAILURE;
    say(summary, e.what());
    return 1;
  }
}
