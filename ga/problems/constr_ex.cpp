#include "ga/problems/constr_ex.hpp"

namespace sptune::ga {

void ConstrEx::do_evaluate(std::span<const double> x, const EvaluationContext&, std::span<double> f,
                           std::span<double> g) const {
  f[0] = x[0];
  f[1] = (1.0 + x[1]) / x[0];
  g[0] = 6.0 - (x[1] + 9.0 * x[0]);
  g[1] = 1.0 + x[1] - 9.0 * x[0];
}

std::vector<double> ConstrEx::pareto_front(std::size_t n) const {
  std::vector<double> out;
  const double lo = 7.0 / 18.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f1 = lo + (n > 1 ? (1.0 - lo) * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0);
    out.push_back(f1);
    out.push_back(f1 <= 2.0 / 3.0 ? (7.0 - 9.0 * f1) / f1 : 1.0 / f1);
  }
  return out;
}

}  // namespace sptune::ga
