#include "optim/refinement.hpp"

#include <cmath>
#include <limits>
#include <nlopt.h>

namespace sptune {

double achievement(const FrontScale& scale, const std::vector<double>& w, const CandidateResult& r) {
  double worst = -std::numeric_limits<double>::infinity(), sum = 0.0;
  for (std::size_t i = 0; i < r.objectives.size(); ++i) {
    const double u = w[i] * scale.normalised(i, r.objectives[i]);
    worst = std::max(worst, u);
    sum += u;
  }
  const double s = worst + 1e-3 * sum + 1e3 * r.violation();
  return std::isfinite(s) ? s : 1e30;
}

RefineResult refine_design(const DesignProblem& problem, const std::vector<double>& start,
                           const CandidateResult& start_result, const FrontScale& scale,
                           const std::vector<double>& weights, ClosedLoopSimulator& sim) {
  const auto genes = problem.genes();
  const std::size_t n = genes.size();
  const ga::SearchSpace space(genes);  // log genes are refined in ln(x)
  RefineResult out{start, start_result, false, 0, "", 0.0, 0.0};
  out.scalar_before = out.scalar_after = achievement(scale, weights, start_result);

  std::vector<double> lo(n), hi(n), u(n), step(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = space.lower(i);
    hi[i] = space.upper(i);
    u[i] = std::min(hi[i], std::max(lo[i], space.encode(i, start[i])));
    step[i] = 0.05 * (hi[i] - lo[i]);
  }
  struct Context {
    const DesignProblem* problem;
    const ga::SearchSpace* space;
    const FrontScale* scale;
    const std::vector<double>* weights;
    ClosedLoopSimulator* sim;
    RefineResult* out;
  } ctx{&problem, &space, &scale, &weights, &sim, &out};
  auto f = [](unsigned dim, const double* uu, double*, void* data) -> double {
    auto& c = *static_cast<Context*>(data);
    std::vector<double> x(dim);
    for (unsigned i = 0; i < dim; ++i) x[i] = c.space->decode(i, uu[i]);
    CandidateResult r = c.problem->evaluate_candidate(x, *c.sim);
    ++c.out->evaluations;
    const double s = achievement(*c.scale, *c.weights, r);
    if (s < c.out->scalar_after && r.violation() == 0.0) {
      c.out->scalar_after = s;
      c.out->x = x;
      c.out->result = std::move(r);
      c.out->improved = true;
    }
    return s;
  };
  const RefineSpec& rs = problem.spec().refine;
  // NLopt's C API (the C++ wrapper library is packaged apart and adds nothing here).
  nlopt_opt opt = nlopt_create(rs.algorithm == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, static_cast<unsigned>(n));
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_maxeval(opt, rs.max_evaluations);
  nlopt_set_min_objective(opt, f, &ctx);
  double value = 0.0;
  const nlopt_result res = nlopt_optimize(opt, u.data(), &value);
  nlopt_destroy(opt);
  out.status = nlopt_result_to_string(res);  // a roundoff-limited stop still keeps the best found
  return out;
}

}  // namespace sptune
