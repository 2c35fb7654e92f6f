#pragma once
// Numbers drawn from a harness's input itself (a stream seeded by FNV-1a of
// the bytes): the values a harness feeds past the loader follow the file, so
// a saved input replays exactly.
#include <cstddef>
#include <cstdint>

#include "lib/model/random_stream.hpp"

namespace sptune::fuzz {

inline RandomStream input_stream(const std::uint8_t* data, std::size_t size) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t k = 0; k < size; ++k) hash = (hash ^ data[k]) * 0x100000001b3ULL;
  return RandomStream(hash);
}

}  // namespace sptune::fuzz
