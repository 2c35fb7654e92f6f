#pragma once
// What every harness asserts: on any bytes, a loader either succeeds or
// throws the project's input error (exit status 2 in the CLI). Anything else
// (another exception, a crash, a sanitizer report, a hang) escapes to
// libFuzzer, which reports it and saves the input.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lib/config/input_error.hpp"

namespace sptune::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

template <class F>
int only_input_errors(F&& load) {
  try {
    load();
  } catch (const InputError&) {
    // the answer for bad input
  }
  return 0;
}

}  // namespace sptune::fuzz
