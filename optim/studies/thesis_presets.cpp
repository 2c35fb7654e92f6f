#include "optim/studies/thesis_presets.hpp"

#include "lib/config/json_loader.hpp"
#include "lib/scenario/embedded_scenarios.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {

ScenarioSpec thesis_scenario(const std::string& name) { return embedded_scenario(name); }

PreparedScenario prepared_thesis_scenario(const std::string& name) {
  return prepare_scenario(thesis_scenario(name), thesis_preset_file(name));
}

ControllerSpec thesis_controller(const std::string& name) {
  const std::string key = "thesis/controllers/" + name;
  const std::string source = embedded_scenario_source(key);
  return load_from_json<ControllerSpec>(parse_json_text(embedded_scenario_text(key), source), JsonPath{source, ""});
}

std::string thesis_preset_file(const std::string& name) { return std::string(embedded_scenario_file(name)); }

}  // namespace sptune
