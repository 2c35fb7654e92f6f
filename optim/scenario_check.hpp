#pragma once
// Every check a command runs on a scenario before it simulates anything, in
// one place: `sptune validate` runs it, and so does every command that reads
// a scenario, so a file that validates is one no command refuses before it
// runs (docs/scenarios.md). Errors are InputErrors naming the file and the
// JSON pointer; the list says what was checked.
#include <string>
#include <vector>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune {

struct ScenarioCheck {
  std::vector<std::string> checked;  // e.g. "platform", "3 cases", "controller task_ismc", "design: 5 genes"
};

ScenarioCheck check_scenario(const ScenarioSpec& scenario, const std::string& source);

}  // namespace sptune
