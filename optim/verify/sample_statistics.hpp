#pragma once
// Summary statistics of one metric over the samples: mean, the 50th, 95th
// and 99th percentiles (linear interpolation between order statistics, the
// R-7 / NumPy default definition) and the maximum. Non-finite values are
// not summarised (they belong to samples that did not finish).
#include <vector>

namespace sptune {

struct SampleStatistics {
  long count = 0;  // values summarised
  double mean = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

SampleStatistics summarise(std::vector<double> values);
// The p-quantile (0 <= p <= 1) of sorted values, R-7 definition.
double quantile_of_sorted(const std::vector<double>& sorted, double p);

}  // namespace sptune
