#include "optim/local_search.hpp"

#include <algorithm>
#include <nlopt.h>

namespace sptune {

LocalSearchResult local_search(const std::vector<ga::Gene>& genes, const std::vector<double>& start,
                               double start_score, const LocalScore& score, const std::string& algorithm,
                               int max_evaluations) {
  const std::size_t n = genes.size();
  const ga::SearchSpace space(genes);
  LocalSearchResult out{start, start_score, false, 0, ""};
  std::vector<double> lo(n), hi(n), u(n), step(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = space.lower(i);
    hi[i] = space.upper(i);
    u[i] = std::min(hi[i], std::max(lo[i], space.encode(i, start[i])));
    step[i] = 0.05 * (hi[i] - lo[i]);
  }
  struct Context {
    const ga::SearchSpace* space;
    const LocalScore* score;
    LocalSearchResult* out;
  } ctx{&space, &score, &out};
  auto f = [](unsigned dim, const double* uu, double*, void* data) -> double {
    auto& c = *static_cast<Context*>(data);
    std::vector<double> x(dim);
    for (unsigned i = 0; i < dim; ++i) x[i] = c.space->decode(i, uu[i]);
    bool keep = false;
    const double s = (*c.score)(x, keep);
    ++c.out->evaluations;
    if (keep && s < c.out->best) {
      c.out->best = s;
      c.out->x = std::move(x);
      c.out->improved = true;
    }
    return s;
  };
  // NLopt's C API (the C++ wrapper library is packaged apart and adds nothing here).
  nlopt_opt opt = nlopt_create(algorithm == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, static_cast<unsigned>(n));
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_maxeval(opt, max_evaluations);
  nlopt_set_min_objective(opt, f, &ctx);
  double value = 0.0;
  const nlopt_result res = nlopt_optimize(opt, u.data(), &value);
  nlopt_destroy(opt);
  out.status = nlopt_result_to_string(res);  // a roundoff-limited stop still keeps the best found
  return out;
}

}  // namespace sptune
