#include "lib/nn/sliding_network.hpp"

#include <cmath>

namespace sptune {

SlidingNetwork::SlidingNetwork(const SlidingNetworkParams& p, int inputs) : p_(p), net_(inputs, p.hidden) {}

void SlidingNetwork::reset(std::uint64_t seed, double sample_period) {
  ts_ = sample_period;
  alpha_ = sample_period / (p_.sdot_filter + sample_period);
  RandomStream rng(seed);
  net_.initialise(rng, p_.init_scale);
  s_prev_ = sdot_ = 0.0;
  k_ = 0;
}

double SlidingNetwork::step(double s, const double* x) {
  if (k_ > 0) {
    const double raw = (s - s_prev_) / ts_;
    sdot_ = k_ == 1 ? raw : sdot_ + alpha_ * (raw - sdot_);
    const double eta = 1.0 / (std::abs(s) + 1.0);
    // dJ/dy = s' ds'/dy with ds'/dy = -1 (the plant gain's size is in the rate).
    if (p_.learning_rate > 0.0) net_.descend(p_.learning_rate * ts_ * eta, -sdot_);
  }
  s_prev_ = s;
  ++k_;
  return net_.forward(x);
}

}  // namespace sptune
