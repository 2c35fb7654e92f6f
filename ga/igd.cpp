#include "ga/igd.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sptune::ga {

double inverted_generational_distance(std::span<const double> reference_front, std::span<const double> approximation,
                                      std::size_t m) {
  if (m == 0 || approximation.empty() || reference_front.empty() || reference_front.size() % m != 0 ||
      approximation.size() % m != 0)
    throw std::invalid_argument("inverted_generational_distance: need non-empty sets of rows of m values");
  double total = 0.0;
  const std::size_t n = reference_front.size() / m;
  for (std::size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < approximation.size(); a += m) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < m; ++k) {
        const double d = reference_front[i * m + k] - approximation[a + k];
        d2 += d * d;
      }
      best = std::min(best, d2);
    }
    total += std::sqrt(best);
  }
  return total / static_cast<double>(n);
}

}  // namespace sptune::ga
