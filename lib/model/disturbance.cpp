#include "lib/model/disturbance.hpp"

#include <cmath>
#include <stdexcept>

namespace sptune {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

DisturbanceSequence::DisturbanceSequence(double max_force, std::uint64_t seed) : max_(max_force) {
  if (!(max_force >= 0.0) || !std::isfinite(max_force))
    throw std::invalid_argument("disturbance max_force must be a finite number >= 0");
  for (auto& w : s_) w = splitmix64(seed);
}

double DisturbanceSequence::uniform() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return static_cast<double>(result >> 11) * 0x1.0p-53;
}

Vec6 DisturbanceSequence::next() {
  Vec6 d;
  for (int i = 0; i < 6; ++i) d(i) = max_ * (2.0 * uniform() - 1.0);
  return d;
}

}  // namespace sptune
