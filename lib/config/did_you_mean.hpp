#pragma once
// Suggests the closest allowed name for a misspelt key ("masss" -> "mass"),
// and the one message for an unknown name.
#include <string>
#include <string_view>
#include <vector>

namespace sptune {

// Returns the candidate with the smallest edit distance if that distance is at
// most a third of the word's length (rounded up, at least 1); "" otherwise.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

// `unknown <what> "x" (did you mean "y"?); allowed: a, b, c`
std::string unknown_name_message(std::string_view what, std::string_view value, const std::vector<std::string>& allowed);

}  // namespace sptune
