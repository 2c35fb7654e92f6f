#pragma once
// The thesis presets a study runs on, from the copies compiled into the
// binary (scenarios/thesis/, lib/CMakeLists.txt), so `sptune reproduce`
// gives the committed results from any working folder.
#include <string>

#include "lib/scenario/prepared_scenario.hpp"

namespace sptune {

// "thesis/ch5_fast_cases" -> scenarios/thesis/ch5_fast_cases.json
ScenarioSpec thesis_scenario(const std::string& name);
// The same, prepared for simulation (errors name the embedded file).
PreparedScenario prepared_thesis_scenario(const std::string& name);
// "task_smc" -> scenarios/thesis/controllers/task_smc.json
ControllerSpec thesis_controller(const std::string& name);
// The repository path of an embedded preset, for the report.
std::string thesis_preset_file(const std::string& name);

}  // namespace sptune
