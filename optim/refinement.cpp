#include "optim/refinement.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "lib/config/input_error.hpp"
#include "optim/local_search.hpp"

namespace sptune {
namespace {

constexpr double kWorseningPenalty = 1e3;  // per unit of normalised objective, as the violation's

}  // namespace

double achievement(const FrontScale& scale, const std::vector<double>& w, const std::vector<double>& objectives,
                   double violation) {
  double worst = -std::numeric_limits<double>::infinity(), sum = 0.0;
  for (std::size_t i = 0; i < objectives.size(); ++i) {
    const double u = w[i] * scale.normalised(i, objectives[i]);
    worst = std::max(worst, u);
    sum += u;
  }
  const double s = worst + 1e-3 * sum + 1e3 * violation;
  return std::isfinite(s) ? s : 1e30;
}

double achievement(const FrontScale& scale, const std::vector<double>& w, const CandidateResult& r) {
  return achievement(scale, w, r.objectives, r.violation());
}

void RefineOptions::validate(const DesignProblem& problem) const {
  const std::size_t m = problem.num_objectives();
  if (start.size() != problem.genes().size())
    throw InputError("refine options: start", "has " + std::to_string(start.size()) + " genes, the problem " +
                                                  std::to_string(problem.genes().size()));
  if (start_result && start_result->objectives.size() != m)
    throw InputError("refine options: start_result", "has " + std::to_string(start_result->objectives.size()) +
                                                         " objectives, the problem " + std::to_string(m));
  if (scale.ideal.size() != m || scale.nadir.size() != m)
    throw InputError("refine options: scale", "needs ideal and nadir of the " + std::to_string(m) + " objectives");
  if (!weights.empty() && weights.size() != m)
    throw InputError("refine options: weights", "needs one weight per objective (" + std::to_string(m) + ") or none");
}

RefineResult refine_design(const DesignProblem& problem, const RefineOptions& options, ClosedLoopSimulator& sim) {
  options.validate(problem);
  const FrontScale& scale = options.scale;
  const std::vector<double> weights =
      options.weights.empty() ? std::vector<double>(problem.num_objectives(), 1.0) : options.weights;
  CandidateResult start_result =
      options.start_result ? *options.start_result : problem.evaluate_candidate(options.start, sim);
  const std::vector<double>& start = options.start;
  RefineResult out{start, std::move(start_result), false, 0, "", 0.0, 0.0};
  out.scalar_before = out.scalar_after = achievement(scale, weights, out.result);
  // The rule that keeps a refined point: feasible, no weighted objective
  // worse than at the start, and a lower scalarisation. Worsening one is
  // also penalised in the score, so that the search stays in the cone of
  // points that dominate the start instead of trading along the front.
  const std::vector<double> start_f = out.result.objectives;
  const auto worsening = [&](const std::vector<double>& f) {
    double w = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (weights[i] > 0.0 && !(f[i] <= start_f[i]))
        w += std::isfinite(f[i]) ? scale.normalised(i, f[i]) - scale.normalised(i, start_f[i]) : 1.0;
    return w;
  };
  const LocalScore score = [&](const std::vector<double>& x, bool& keep) {
    CandidateResult r = problem.score_candidate(x, sim);  // parameters written for the kept one only
    const double worse = worsening(r.objectives);
    const double s = achievement(scale, weights, r);
    keep = r.violation() == 0.0 && worse == 0.0;
    if (keep && s < out.scalar_after) {
      out.scalar_after = s;
      r.params = problem.layout().parameters(x);
      out.result = std::move(r);
    }
    return s + kWorseningPenalty * worse;
  };
  const RefineSpec& rs = problem.spec().refine;
  const LocalSearchResult ls = local_search(problem.genes(), start, out.scalar_before, score, rs.algorithm,
                                            rs.max_evaluations);
  out.x = ls.x;
  out.improved = ls.improved;
  out.evaluations = ls.evaluations;
  out.status = ls.status;
  return out;
}

}  // namespace sptune
