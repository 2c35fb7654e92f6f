// sptune.Scenario: a scenario file or embedded preset, loaded and checked as
// `sptune validate` checks it, its sections readable as dicts.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "lib/config/json_saver.hpp"
#include "lib/scenario/embedded_scenarios.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/scenario_check.hpp"
#include "python/bindings.hpp"
#include "python/json_objects.hpp"
#include "python/scenario_handle.hpp"

namespace py = pybind11;

namespace sptune::python {
namespace {

ScenarioHandle checked(ScenarioSpec spec, std::string source) {
  const ScenarioCheck c = check_scenario(spec, source);
  return {std::move(spec), std::move(source), c.checked, c.warnings};
}

// Python warnings, as the CLI prints them on stderr.
void warn(const ScenarioHandle& s) {
  for (const std::string& w : s.warnings)
    if (PyErr_WarnEx(PyExc_UserWarning, w.c_str(), 2) < 0) throw py::error_already_set();
}

py::object optional_section(const std::optional<nlohmann::json>& section) {
  return section ? to_python(*section) : py::none();
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "Scenario", R"(A scenario: platform, controller, cases, design and uncertainty sections.

Scenario(path) loads a JSON scenario file, Scenario.from_dict(doc) a dict of the same layout, and
Scenario.preset(name) one compiled into sptune
("design" is the default design, "simulate" the default simulation, "examples/robust_task_ismc"
the two-case design). Both run every check `sptune validate` runs and raise InputError naming
the file and key; plausibility warnings are issued as UserWarning.)")
      .def(py::init([](const std::filesystem::path& path) {
             ScenarioHandle s = checked(load_scenario_file(path), path.string());
             warn(s);
             return s;
           }),
           py::arg("path"))
      .def_static(
          "preset",
          [](const std::string& name) {
            ScenarioHandle s = checked(embedded_scenario(name), embedded_scenario_source(name));
            warn(s);
            return s;
          },
          py::arg("name"), "An embedded scenario by name (see Scenario.presets()).")
      .def_static(
          "from_dict",
          [](const py::dict& doc, const std::string& source) {
            ScenarioHandle h = checked(load_scenario(to_json(doc, source), source), source);
            warn(h);
            return h;
          },
          py::arg("doc"), py::arg("source") = "<dict>",
          "A scenario from a dict with the layout of a scenario file (e.g. another's to_dict(), changed); "
          "`source` names it in errors.")
      .def_static("presets", &embedded_scenario_names, "The names of the embedded scenarios.")
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.spec.name; })
      .def_property_readonly("description", [](const ScenarioHandle& s) { return s.spec.description; })
      .def_property_readonly("source", [](const ScenarioHandle& s) { return s.source; },
                             "The file path, or the embedded scenario's name as errors give it.")
      .def_property_readonly(
          "cases",
          [](const ScenarioHandle& s) {
            std::vector<std::string> names;
            for (const CaseSpec& c : s.spec.cases) names.push_back(c.name);
            return names;
          },
          "The case names, in order.")
      .def_property_readonly(
          "controller",
          [](const ScenarioHandle& s) {
            return s.spec.controller ? to_python(save_value(*s.spec.controller)) : py::none();
          },
          "The scenario's controller as {'type': ..., 'params': {...}}, or None.")
      .def_property_readonly("design", [](const ScenarioHandle& s) { return optional_section(s.spec.design); },
                             "The design section as a dict, or None.")
      .def_property_readonly("uncertainty",
                             [](const ScenarioHandle& s) { return optional_section(s.spec.uncertainty); },
                             "The uncertainty section as a dict, or None.")
      .def_property_readonly("checked", [](const ScenarioHandle& s) { return s.checked; },
                             "What the checks covered, as `sptune validate` lists it.")
      .def_property_readonly("warnings", [](const ScenarioHandle& s) { return s.warnings; })
      .def("to_dict", [](const ScenarioHandle& s) { return to_python(save_value(s.spec)); },
           "The whole scenario as loaded (defaults filled in) as a dict.")
      .def("__repr__", [](const ScenarioHandle& s) {
        return "<sptune.Scenario " + s.spec.name + " from " + s.source + ", " + std::to_string(s.spec.cases.size()) +
               " case(s)>";
      });
}

}  // namespace sptune::python
