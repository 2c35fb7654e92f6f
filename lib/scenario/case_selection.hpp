#pragma once
// Cases of a scenario picked by name, as a design or an uncertainty section
// names them.
#include <string>
#include <vector>

#include "lib/config/json_path.hpp"
#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

// Indices of the cases named in `names` (at `at`/0, `at`/1, ...; unknown
// names fail with a suggestion), all cases when `names` is empty; throws
// `empty_message` at the scenario's /cases when that leaves none.
std::vector<std::size_t> case_indices(const ScenarioSpec& s, const std::vector<std::string>& names, const JsonPath& at,
                                      const std::string& empty_message);

}  // namespace sptune
