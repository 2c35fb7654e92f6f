#include "ga/problems/binh_korn.hpp"

#include <cmath>

namespace sptune::ga {

void BinhKorn::do_evaluate(std::span<const double> v, const EvaluationContext&, std::span<double> f,
                           std::span<double> g) const {
  const double x = v[0], y = v[1];
  f[0] = 4.0 * x * x + 4.0 * y * y;
  f[1] = (x - 5.0) * (x - 5.0) + (y - 5.0) * (y - 5.0);
  g[0] = (x - 5.0) * (x - 5.0) + y * y - 25.0;
  g[1] = 7.7 - (x - 8.0) * (x - 8.0) - (y + 3.0) * (y + 3.0);
}

std::vector<double> BinhKorn::pareto_front(std::size_t n) const {
  // Parametrised by arc position s in [0, 1]: the diagonal x = y in [0, 3]
  // has length 3 sqrt 2, the edge y = 3, x in [3, 5] length 2.
  std::vector<double> out;
  const double diagonal = 3.0 * std::sqrt(2.0), total = diagonal + 2.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = n > 1 ? total * static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    const double x = s <= diagonal ? s / std::sqrt(2.0) : 3.0 + (s - diagonal);
    const double y = s <= diagonal ? x : 3.0;
    out.push_back(4.0 * x * x + 4.0 * y * y);
    out.push_back((x - 5.0) * (x - 5.0) + (y - 5.0) * (y - 5.0));
  }
  return out;
}

}  // namespace sptune::ga
