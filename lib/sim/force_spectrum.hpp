#pragma once
// The dominant frequency of the leg forces: where their spectrum, summed over
// the six legs, has its largest peak. The thesis judges a control signal by
// it ("the initial swing is having frequency less than 50 Hz", 6.5.2.2); the
// chattering index alone cannot tell a fast trajectory from a chatter at the
// sample rate. Definition: docs/metrics.md.
#include <cstddef>
#include <vector>

namespace sptune {

// `forces` holds `samples` rows of six leg forces (row-major), one per control
// sample of period `sample_period`. Each leg's mean is removed, the record is
// padded with zeros to a power of two N, and the frequency k / (N Ts) of the
// bin 1 <= k <= N/2 with the largest summed power |X_k|^2 is returned (the
// lowest such k on a tie); 0 when fewer than 4 samples or the forces are
// constant.
double dominant_force_frequency(const std::vector<double>& forces, std::size_t samples, double sample_period);

}  // namespace sptune
