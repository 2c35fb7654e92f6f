#include "python/controller_argument.hpp"

#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "lib/scenario/gains_file.hpp"
#include "python/json_objects.hpp"

namespace py = pybind11;

namespace sptune::python {

ControllerSpec controller_of(const ScenarioHandle& s, const py::object& controller, JsonPath& at) {
  if (controller.is_none()) {
    if (!s.spec.controller)
      throw InputError(JsonPath{s.source, ""}.where(), "the scenario has no \"controller\"; pass controller=...");
    at = JsonPath{s.source, "/controller"};
    return *s.spec.controller;
  }
  std::string source = "controller";
  nlohmann::json doc;
  if (py::isinstance<py::dict>(controller)) {
    doc = to_json(controller, source);
  } else {
    source = controller.cast<std::filesystem::path>().string();
    doc = read_json_file(source);
  }
  std::optional<GainsFile> gains;
  ControllerSpec spec = load_controller_document(doc, source, at, &gains);
  if (gains) {
    const GainsScenarioComparison c = compare_gains_to_scenario(*gains, s.spec);
    if (c.match == GainsScenarioMatch::other_platform)
      throw InputError(source, gains_mismatch_message(*gains, c, s.spec, s.source));
    if (c.match == GainsScenarioMatch::other_scenario)
      if (PyErr_WarnEx(PyExc_UserWarning, (source + ": " + gains_mismatch_message(*gains, c, s.spec, s.source)).c_str(), 2) < 0)
        throw py::error_already_set();  // warnings turned into errors
  }
  return spec;
}

}  // namespace sptune::python
