#pragma once
// A committed scenario loaded for a test: its horizon shortened, every case
// selected, its design section (when it has one) read. The test target
// defines SPTUNE_SOURCE_DIR.
#include <string>
#include <vector>

#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_spec.hpp"

namespace sptune::test {

struct DesignScenario {
  ScenarioSpec spec;
  std::string path;
  DesignSpec design;  // default when the scenario has no design section
  PreparedScenario prepared;
  std::vector<std::size_t> cases;
};

// `file` relative to scenarios/.
inline DesignScenario load_design_scenario(const std::string& file, double horizon) {
  const std::string path = std::string(SPTUNE_SOURCE_DIR) + "/scenarios/" + file;
  ScenarioSpec spec = load_scenario_file(path);
  spec.simulation.horizon = horizon;
  for (CaseSpec& c : spec.cases) c.horizon.reset();
  DesignSpec design;
  if (spec.design) design = load_from_json<DesignSpec>(*spec.design, JsonPath{path, "/design"});
  PreparedScenario prepared = prepare_scenario(spec, path);
  std::vector<std::size_t> cases;
  for (std::size_t i = 0; i < prepared.cases.size(); ++i) cases.push_back(i);
  return {std::move(spec), path, std::move(design), std::move(prepared), std::move(cases)};
}

}  // namespace sptune::test
