#pragma once
// The engine's only source of randomness. xoshiro256** (Blackman & Vigna) with
// our own uniform-double and bounded-integer mappings, so a seed gives the same
// stream with any standard library: std:: distributions are implementation-
// defined and std::shuffle's algorithm is too.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace sptune::ga {

// SplitMix64 finaliser: a bijective 64-bit mix, used to expand seeds.
std::uint64_t splitmix64_mix(std::uint64_t z);

// The seed handed to the problem for individual `index` of generation
// `generation`. A pure function of its arguments, derived on the master
// thread before dispatch, so evaluation results never depend on scheduling.
std::uint64_t evaluation_seed(std::uint64_t run_seed, std::uint64_t generation, std::uint64_t index);

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t next();
  // Uniform on [0, 1) from the top 53 bits.
  double uniform();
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
  std::array<std::uint64_t, 4> s_{};
};

}  // namespace sptune::ga
