#pragma once
// Names chosen from a fixed list (a controller type, an integrator, a case):
// the one message for an unknown name, with a "did you mean" and the list.
#include <string>
#include <string_view>
#include <vector>

#include "lib/config/json_loader.hpp"

namespace sptune {

// `unknown <what> "x" (did you mean "y"?); allowed: a, b, c`
std::string unknown_name_message(std::string_view what, std::string_view value, const std::vector<std::string>& allowed);

// Fails at `key` of `c` unless `value` is one of `allowed`.
void check_choice(const FieldChecker& c, std::string_view key, const std::string& value,
                  const std::vector<std::string>& allowed);

}  // namespace sptune
