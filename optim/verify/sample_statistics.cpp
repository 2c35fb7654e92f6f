#include "optim/verify/sample_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace sptune {

double quantile_of_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double t = h - static_cast<double>(lo);
  if (t == 0.0 || sorted[hi] == sorted[lo]) return sorted[lo];  // also keeps inf - inf out
  if (std::isinf(sorted[hi])) return sorted[hi];
  return sorted[lo] + t * (sorted[hi] - sorted[lo]);
}

SampleStatistics summarise(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  SampleStatistics s;
  s.count = static_cast<long>(values.size());
  if (values.empty()) {
    s.mean = s.p50 = s.p95 = s.p99 = s.max = NAN;
    return s;
  }
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;  // sorted order: the same sum for any thread count
  s.mean = sum / static_cast<double>(values.size());
  s.p50 = quantile_of_sorted(values, 0.50);
  s.p95 = quantile_of_sorted(values, 0.95);
  s.p99 = quantile_of_sorted(values, 0.99);
  s.max = values.back();
  return s;
}

}  // namespace sptune
