#pragma once
// Names chosen from a fixed list (a controller type, a case): refused with
// the one message for an unknown name (unknown_name_message, did_you_mean.hpp).
// A field whose names are fixed in the code is better an enum (named_enum.hpp).
#include <string>
#include <string_view>
#include <vector>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/field_checker.hpp"

namespace sptune {

// Fails at `key` of `c` unless `value` is one of `allowed`.
void check_choice(const FieldChecker& c, std::string_view key, const std::string& value,
                  const std::vector<std::string>& allowed);

}  // namespace sptune
