#pragma once
// SplitMix64 (Steele, Lea and Flood, with Vigna's constants): a bijective
// 64-bit mix and the generator step built on it. Every seed in sptune is
// expanded through it, in ga/ and lib/ alike.
#include <cstdint>

namespace sptune {

// The generator's increment: 2^64 divided by the golden ratio.
inline constexpr std::uint64_t kSplitMix64Increment = 0x9e3779b97f4a7c15ULL;

// The SplitMix64 finaliser.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// One draw of the SplitMix64 generator whose state is `state` (advanced).
constexpr std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += kSplitMix64Increment;
  return splitmix64_mix(state);
}

}  // namespace sptune
