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

}  // namespace sptune::python
