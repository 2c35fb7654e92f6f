#pragma once
// Controllers by name. Adding a controller = one new file (its Params struct
// with visit_fields and the class) plus one line in controller_registry.cpp.
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/config/field_checker.hpp"
#include "lib/config/json_path.hpp"
#include "lib/control/controller.hpp"
#include "lib/control/controller_parameters.hpp"

namespace sptune {

class Platform;

// {"type": "task_ismc", "params": {...}} in scenarios and controller files.
struct ControllerSpec {
  std::string type;
  nlohmann::json params = nlohmann::json::object();
  std::optional<std::string> description;  // what a preset is, where its values come from

  template <class V>
  void visit_fields(V& v) {
    v.field("type", type, {.description = "controller type (see `sptune controllers`)"});
    v.field("description", description, {.description = "what this controller setting is and where its values come from"});
    v.field("params", params, {.description = "the controller's named parameters", .required = false});
  }
  // Fuzzy system files named in the parameters are read here, relative to
  // this document (lib/fuzzy/fuzzy_system_spec.hpp).
  void resolve(const FieldChecker& c);
};

std::vector<std::string> controller_types();

// The typed parameters of a spec (the JSON edge). Throws InputError naming
// `at` (file + path of the spec) for an unknown type, unknown or out-of-range
// parameters.
std::unique_ptr<ControllerParameters> load_controller_parameters(const ControllerSpec& spec, const JsonPath& at);

// load_controller_parameters(spec, at)->make_controller(nominal), for one
// controller. `nominal` must outlive the controller.
std::unique_ptr<Controller> make_controller(const ControllerSpec& spec, const Platform& nominal, const JsonPath& at);

// The full parameter set with defaults filled in (validated), for outputs.
nlohmann::json normalized_parameters(const ControllerSpec& spec, const JsonPath& at);

// JSON Schema of one controller type's parameters (units in "x-unit").
nlohmann::json controller_parameter_schema(const std::string& type);

}  // namespace sptune
