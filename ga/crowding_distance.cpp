#include "ga/crowding_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sptune::ga {

void crowding_distance(std::span<const double> objectives, std::size_t m, std::span<const std::size_t> front,
                       std::span<double> crowding) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t s = front.size();
  for (std::size_t p : front) crowding[p] = 0.0;
  if (s <= 2) {
    for (std::size_t p : front) crowding[p] = inf;
    return;
  }
  std::vector<std::size_t> order(s);  // positions in `front`
  for (std::size_t j = 0; j < m; ++j) {
    auto value = [&](std::size_t pos) { return objectives[front[pos] * m + j]; };
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const double va = value(a), vb = value(b);
      return va < vb || (va == vb && a < b);
    });
    const double lo = value(order.front()), hi = value(order.back());
    crowding[front[order.front()]] = inf;
    crowding[front[order.back()]] = inf;
    const double range = hi - lo;
    if (!(range > 0.0) || !std::isfinite(range)) continue;
    for (std::size_t r = 1; r + 1 < s; ++r)
      crowding[front[order[r]]] += (value(order[r + 1]) - value(order[r - 1])) / range;
  }
}

}  // namespace sptune::ga
