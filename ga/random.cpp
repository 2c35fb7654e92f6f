#include "ga/random.hpp"

#include <cstdio>
#include <sstream>
#include <utility>

#include "ga/config_error.hpp"

namespace sptune::ga {
namespace {

constexpr std::uint64_t kGolden = kSplitMix64Increment;
constexpr const char* kTag = "xoshiro256**";

}  // namespace

std::uint64_t evaluation_seed(std::uint64_t run_seed, std::uint64_t generation, std::uint64_t index) {
  // Distinct odd offsets keep this domain apart from the engine stream's seeding.
  std::uint64_t h = splitmix64_mix(run_seed + 0x5851f42d4c957f2dULL);
  h = splitmix64_mix(h ^ (generation * kGolden + 0x14057b7ef767814fULL));
  return splitmix64_mix(h ^ (index * kGolden + 0x2545f4914f6cdd1dULL));
}

std::size_t Rng::index(std::size_t n) {
  // Reject the lowest 2^64 mod n outputs so every residue is equally likely.
  const std::uint64_t range = n;
  const std::uint64_t threshold = (0 - range) % range;
  std::uint64_t r = next();
  while (r < threshold) r = next();
  return static_cast<std::size_t>(r % range);
}

void Rng::shuffle(std::span<std::size_t> values) {
  for (std::size_t i = values.size(); i > 1; --i) std::swap(values[i - 1], values[index(i)]);
}

std::string Rng::to_text() const {
  std::string out = kTag;
  char word[20];
  for (const auto w : gen_.state()) {
    std::snprintf(word, sizeof word, " %016llx", static_cast<unsigned long long>(w));
    out += word;
  }
  return out;
}

Rng Rng::from_text(const std::string& text) {
  std::istringstream in(text);
  std::string tag;
  in >> tag;
  Xoshiro256::State state{};
  bool ok = tag == kTag;
  for (auto& word : state) {
    std::string hex;
    if (!(in >> hex) || hex.size() != 16 || hex.find_first_not_of("0123456789abcdef") != std::string::npos) {
      ok = false;
      break;
    }
    word = std::stoull(hex, nullptr, 16);
  }
  std::string rest;
  if (in >> rest) ok = false;
  if (ok && state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) ok = false;
  if (!ok) throw ConfigError("rng state '" + text + "': expected \"" + kTag + "\" followed by 4 16-digit hex words, not all zero");
  Rng rng;
  rng.gen_ = Xoshiro256::from_state(state);
  return rng;
}

}  // namespace sptune::ga
