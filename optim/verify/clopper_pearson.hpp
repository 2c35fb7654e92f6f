#pragma once
// The exact (Clopper-Pearson) confidence interval of a failure probability
// from `failures` in `samples` Bernoulli trials: the beta quantiles
// B(a/2; k, n-k+1) and B(1-a/2; k+1, n-k), with 0 and 1 at the ends.
// Conservative: it covers the true probability at least 1-a of the time.
#include <array>

namespace sptune {

std::array<double, 2> clopper_pearson(long failures, long samples, double confidence = 0.95);

}  // namespace sptune
