#pragma once
// A scenario as the Python module holds it: the loaded and checked
// specification and the name its errors use (a file path or "<embedded ...>").
#include <string>
#include <vector>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune::python {

struct ScenarioHandle {
  ScenarioSpec spec;
  std::string source;
  std::vector<std::string> checked, warnings;  // what `sptune validate` reports
};

// Loads and runs every check `sptune validate` runs; InputError on bad input.
ScenarioHandle load_scenario_handle(const std::string& path);
ScenarioHandle embedded_scenario_handle(const std::string& name);

}  // namespace sptune::python
