#include "lib/model/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace sptune {

DisturbanceSequence::DisturbanceSequence(double max_force, std::uint64_t seed) : max_(max_force), rng_(seed) {
  if (!(max_force >= 0.0) || !std::isfinite(max_force))
    throw std::invalid_argument("disturbance max_force must be a finite number >= 0");
}

Vec6 DisturbanceSequence::next() {
  Vec6 d;
  for (int i = 0; i < 6; ++i) d(i) = max_ * (2.0 * rng_.uniform() - 1.0);
  return d;
}

}  // namespace sptune
