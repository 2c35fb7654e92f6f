#pragma once
// Checks that a scenario describes a platform that could exist and a task it
// can do, before anything runs (docs/scenarios.md#plausibility): what is
// surely wrong is an InputError naming the file and key; what is only
// unusual is a note the commands print as a warning.
//   errors:   geometry that looks like millimetres; a singular home pose;
//             a leg part's centre of mass beyond the leg; leg forces at rest
//             at home beyond the actuator limit; a reference that leaves the
//             safety box (the simulation would stop there)
//   warnings: an ill-conditioned home pose; a body's centre of mass far
//             outside it; a reference that leaves the workspace
#include <string>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"

namespace sptune {

struct PlausibilityNote {
  std::string where;    // file: /json/pointer
  std::string message;
};

std::vector<PlausibilityNote> check_plausibility(const PreparedScenario& prepared, const std::string& source);

}  // namespace sptune
