#pragma once
// Suggests the closest allowed name for a misspelt key ("masss" -> "mass").
#include <string>
#include <string_view>
#include <vector>

namespace sptune {

// Returns the candidate with the smallest edit distance if that distance is at
// most a third of the word's length (rounded up, at least 1); "" otherwise.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sptune
