#include "ga/polynomial_mutation.hpp"

#include <algorithm>
#include <cmath>

namespace sptune::ga {

void polynomial_mutation(const SearchSpace& space, double probability, double eta, std::span<double> x, Rng& rng) {
  const double power = 1.0 / (eta + 1.0);
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (rng.uniform() >= probability) continue;
    const double lo = space.lower(i), hi = space.upper(i);
    const double range = hi - lo;
    if (!(range > 0.0)) continue;
    const double y = space.encode(i, x[i]);
    const double u = rng.uniform();
    double delta;
    if (u < 0.5) {
      const double room = 1.0 - (y - lo) / range;
      delta = std::pow(2.0 * u + (1.0 - 2.0 * u) * std::pow(room, eta + 1.0), power) - 1.0;
    } else {
      const double room = 1.0 - (hi - y) / range;
      delta = 1.0 - std::pow(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(room, eta + 1.0), power);
    }
    x[i] = space.decode(i, std::clamp(y + delta * range, lo, hi));
  }
}

}  // namespace sptune::ga
