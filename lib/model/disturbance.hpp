#pragma once
// External leg-force disturbance: per leg uniform in [-max, max], one draw
// per control period (held in between), from a seeded generator owned by the
// simulation. Same seed => same sequence on every platform and thread count
// (xoshiro256** seeded by SplitMix64; no std:: distributions, whose output is
// implementation-defined).
#include <array>
#include <cstdint>

#include "lib/model/types.hpp"

namespace sptune {

class DisturbanceSequence {
 public:
  DisturbanceSequence(double max_force, std::uint64_t seed);

  // The disturbance for the next control period.
  Vec6 next();
  double max_force() const { return max_; }

 private:
  double uniform();  // [0, 1) with 53 random bits
  double max_;
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace sptune
