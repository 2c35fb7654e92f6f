#pragma once
// The engine's only source of randomness: xoshiro256** (base/xoshiro256.hpp)
// with our own bounded-integer mapping and shuffle, so a seed gives the same
// stream with any standard library: std:: distributions are implementation-
// defined and std::shuffle's algorithm is too.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "base/splitmix64.hpp"
#include "base/xoshiro256.hpp"

namespace sptune::ga {

// SplitMix64 finaliser: a bijective 64-bit mix, used to expand seeds.
using sptune::splitmix64_mix;

// The seed handed to the problem for individual `index` of generation
// `generation`. A pure function of its arguments, derived on the master
// thread before dispatch, so evaluation results never depend on scheduling.
std::uint64_t evaluation_seed(std::uint64_t run_seed, std::uint64_t generation, std::uint64_t index);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : gen_(seed) {}

  std::uint64_t next() { return gen_.next(); }
  // Uniform on [0, 1) from the top 53 bits.
  double uniform() { return gen_.uniform(); }
  // Uniform integer in [0, n) without modulo bias (rejection); n > 0.
  std::size_t index(std::size_t n);
  // Fisher-Yates shuffle driven by index().
  void shuffle(std::span<std::size_t> values);

  // Text form of the full state ("xoshiro256** " + 4 hex words) and its inverse;
  // from_text throws ConfigError on malformed input.
  std::string to_text() const;
  static Rng from_text(const std::string& text);

  bool operator==(const Rng&) const = default;

 private:
  Xoshiro256 gen_;
};

}  // namespace sptune::ga
