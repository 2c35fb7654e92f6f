#pragma once
// Bit-for-bit equality of two arrays of doubles (NaN equal to the same NaN,
// -0 unequal to +0): what determinism tests compare.
#include <cstring>
#include <span>

namespace sptune::test {

inline bool same_bits(std::span<const double> a, std::span<const double> b) {
  // memcmp's pointers must not be null, even for no bytes (an empty span's may be).
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace sptune::test
