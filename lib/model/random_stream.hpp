#pragma once
// A small seeded random stream (xoshiro256**, base/xoshiro256.hpp, the GA
// engine's generator too) with uniform and normal draws written out here,
// not taken from std:: distributions (whose output is implementation-
// defined): the same seed gives the same numbers on every platform, compiler
// and thread count.
#include <cmath>
#include <cstdint>

#include "base/splitmix64.hpp"
#include "base/xoshiro256.hpp"

namespace sptune {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed) : gen_(seed) {}

  std::uint64_t next_u64() { return gen_.next(); }
  // [0, 1) with 53 random bits.
  double uniform() { return gen_.uniform(); }
  // Standard normal by Box-Muller (one of the pair; simple and exact).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  // One SplitMix64 draw from `x` (advanced): seeds for the streams of the
  // parts of one simulation, taken in a fixed order from its seed.
  static std::uint64_t splitmix64(std::uint64_t& x) { return splitmix64_next(x); }

 private:
  Xoshiro256 gen_;
};

}  // namespace sptune
