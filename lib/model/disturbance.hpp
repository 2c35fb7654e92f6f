#pragma once
// External leg-force disturbance: per leg uniform in [-max, max], one draw
// per control period (held in between), from a seeded stream owned by the
// simulation. Same seed => same sequence on every platform and thread count.
#include <cstdint>

#include "lib/model/random_stream.hpp"
#include "lib/model/types.hpp"

namespace sptune {

class DisturbanceSequence {
 public:
  DisturbanceSequence(double max_force, std::uint64_t seed);

  // The disturbance for the next control period.
  Vec6 next();
  double max_force() const { return max_; }

 private:
  double max_;
  RandomStream rng_;
};

}  // namespace sptune
