#pragma once
// Every check a command runs on a scenario before it simulates anything, in
// one place: `sptune validate` runs it, and so does every command that reads
// a scenario, so a file that validates is one no command refuses before it
// runs (docs/scenarios.md), and a platform or task that cannot be right
// (lib/scenario/plausibility.hpp) is refused before it runs. Errors are
// InputErrors naming the file and the JSON pointer; the result lists what was
// checked and what is unusual.
#include <string>
#include <vector>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

struct ScenarioCheck {
  std::vector<std::string> checked;   // e.g. "platform", "3 cases", "controller task_ismc", "design: 5 genes"
  std::vector<std::string> warnings;  // "file: /pointer: what is unusual" (lib/scenario/plausibility.hpp)
};

ScenarioCheck check_scenario(const ScenarioSpec& scenario, const std::string& source);

}  // namespace sptune
