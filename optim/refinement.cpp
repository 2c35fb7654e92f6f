#include "optim/refinement.hpp"

#include <cmath>
#include <limits>

#include "optim/local_search.hpp"

namespace sptune {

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

RefineResult refine_design(const DesignProblem& problem, const std::vector<double>& start,
                           const CandidateResult& start_result, const FrontScale& scale,
                           const std::vector<double>& weights, ClosedLoopSimulator& sim) {
  RefineResult out{start, start_result, false, 0, "", 0.0, 0.0};
  out.scalar_before = out.scalar_after = achievement(scale, weights, start_result);
  const LocalScore score = [&](const std::vector<double>& x, bool& keep) {
    CandidateResult r = problem.evaluate_candidate(x, sim);
    const double s = achievement(scale, weights, r);
    keep = r.violation() == 0.0;
    if (keep && s < out.scalar_after) {
      out.scalar_after = s;
      out.result = std::move(r);
    }
    return s;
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
