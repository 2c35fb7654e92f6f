#pragma once
// A scenario: the platform (absent = the thesis platform), its payload and
// actuators, the controller, the simulation settings and the cases. The
// design section is added by the design issue; the top level rejects unknown
// keys like every other level.
#include <optional>
#include <string>
#include <vector>

#include "lib/control/controller_registry.hpp"
#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform_spec.hpp"
#include "lib/scenario/case_spec.hpp"
#include "lib/sim/sim_options.hpp"

namespace sptune {

inline constexpr int kScenarioSchemaVersion = 1;

struct ScenarioSpec {
  int schema_version = kScenarioSchemaVersion;
  std::string name;
  std::string description;
  PlatformSpec platform;                 // filled with the thesis platform when absent
  std::optional<RigidBodySpec> payload;  // rigid body fixed to the platform (summary, model)
  ActuatorSpec actuators;
  std::optional<ControllerSpec> controller;
  SimOptions simulation;
  std::vector<CaseSpec> cases;
  std::optional<nlohmann::json> design;  // read by optim/ (DesignSpec), which lib/ does not know
  std::optional<nlohmann::json> uncertainty;  // read by optim/ (UncertaintySpec) for `sptune verify`

  template <class V>
  void visit_fields(V& v) {
    v.field("schema_version", schema_version,
            {.description = "scenario format version",
             .bounds = Bounds::closed(kScenarioSchemaVersion, kScenarioSchemaVersion)});
    v.field("name", name, {.description = "short name, used in output folder names"});
    v.field("description", description, {.required = false});
    v.field("platform", platform, {.description = "the platform (absent = the thesis platform)", .required = false});
    v.field("payload", payload, {.description = "rigid payload fixed to the platform (absent = none)"});
    v.field("actuators", actuators, {.required = false});
    v.field("controller", controller, {.description = "controller used by simulate and step"});
    v.field("simulation", simulation, {.description = "default simulation settings of the cases", .required = false});
    v.field("cases", cases, {.description = "simulation cases", .required = false});
    v.field("design", design, {.description = "the design problem of `sptune design` (docs/design.md)"});
    v.field("uncertainty", uncertainty,
            {.description = "what `sptune verify` draws each Monte-Carlo sample from (docs/verify.md)"});
  }
  void check(const FieldChecker& c) const;
};

}  // namespace sptune
