#pragma once
// xoshiro256** (Blackman and Vigna), the generator behind every random
// stream in sptune: the GA engine's (ga/random.hpp) and the seeded draws of
// the simulation core (lib/model/random_stream.hpp). Seeded by SplitMix64 as
// its authors recommend, it gives 64-bit words and uniform doubles from their
// top 53 bits, written out here rather than taken from std:: distributions
// (whose output is implementation-defined): a seed gives the same stream with
// any compiler and standard library. Other mappings (bounded integers, normal
// draws) belong to the streams built on it.
#include <array>
#include <cstdint>

#include "base/splitmix64.hpp"

namespace sptune {

class Xoshiro256 {
 public:
  using State = std::array<std::uint64_t, 4>;

  // The four state words are four SplitMix64 draws from `seed`: never all zero.
  constexpr explicit Xoshiro256(std::uint64_t seed = 0) {
    for (auto& word : s_) word = splitmix64_next(seed);
  }
  // A saved state (see state()); the caller refuses an all-zero one.
  static constexpr Xoshiro256 from_state(const State& state) {
    Xoshiro256 g;
    g.s_ = state;
    return g;
  }

  constexpr std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform on [0, 1) from the top 53 bits.
  constexpr double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  constexpr const State& state() const { return s_; }
  bool operator==(const Xoshiro256&) const = default;

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_{};
};

}  // namespace sptune
