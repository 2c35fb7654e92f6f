#include "ga/sbx_crossover.hpp"

#include <algorithm>
#include <cmath>

namespace sptune::ga {
namespace {

// Quantile of the spread factor, with its tail beyond the bound folded away:
// beta measures the room between the nearer parent and the bound.
double spread(double u, double beta, double eta) {
  const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
  if (u <= 1.0 / alpha) return std::pow(u * alpha, 1.0 / (eta + 1.0));
  return std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
}

}  // namespace

void sbx_crossover(const SearchSpace& space, double probability, double eta, std::span<const double> parent1,
                   std::span<const double> parent2, std::span<double> child1, std::span<double> child2, Rng& rng) {
  std::copy(parent1.begin(), parent1.end(), child1.begin());
  std::copy(parent2.begin(), parent2.end(), child2.begin());
  if (rng.uniform() >= probability) return;
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (rng.uniform() > 0.5) continue;
    const double a = space.encode(i, parent1[i]), b = space.encode(i, parent2[i]);
    if (std::fabs(a - b) <= 1e-14) continue;
    const double y1 = std::min(a, b), y2 = std::max(a, b);
    const double lo = space.lower(i), hi = space.upper(i);
    const double u = rng.uniform();
    const double gap = y2 - y1;
    double c1 = 0.5 * ((y1 + y2) - spread(u, 1.0 + 2.0 * (y1 - lo) / gap, eta) * gap);
    double c2 = 0.5 * ((y1 + y2) + spread(u, 1.0 + 2.0 * (hi - y2) / gap, eta) * gap);
    c1 = std::clamp(c1, lo, hi);
    c2 = std::clamp(c2, lo, hi);
    if (rng.uniform() <= 0.5) std::swap(c1, c2);
    child1[i] = space.decode(i, c1);
    child2[i] = space.decode(i, c2);
  }
}

}  // namespace sptune::ga
