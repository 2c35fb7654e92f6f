#include "lib/scenario/case_selection.hpp"

#include <algorithm>

#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"

namespace sptune {

std::vector<std::size_t> case_indices(const ScenarioSpec& s, const std::vector<std::string>& names, const JsonPath& at,
                                      const std::string& empty_message) {
  std::vector<std::string> all;
  for (const auto& c : s.cases) all.push_back(c.name);
  std::vector<std::size_t> out;
  if (names.empty())
    for (std::size_t i = 0; i < s.cases.size(); ++i) out.push_back(i);
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto it = std::find(all.begin(), all.end(), names[j]);
    if (it == all.end()) throw InputError(at.index(j).where(), unknown_name_message("case", names[j], all));
    out.push_back(static_cast<std::size_t>(it - all.begin()));
  }
  if (out.empty()) throw InputError(JsonPath{at.file, "/cases"}.where(), empty_message);
  return out;
}

}  // namespace sptune
