#pragma once
// The `controller=` argument of simulate and verify: None (the scenario's),
// a dict ({"type", "params"} or a gains.json document) or the path of a file
// holding either. A gains file designed on another scenario warns (Python
// UserWarning); one for another platform geometry is an InputError.
#include <pybind11/pybind11.h>

#include "lib/config/json_path.hpp"
#include "lib/control/controller_registry.hpp"
#include "python/scenario_handle.hpp"

namespace sptune::python {

// `at` is set to where the controller spec lies, for error messages.
ControllerSpec controller_of(const ScenarioHandle& s, const pybind11::object& controller, JsonPath& at);

}  // namespace sptune::python
