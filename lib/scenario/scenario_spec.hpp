#pragma once
// A scenario: the platform, its payload and actuators. Later sections (cases,
// controller, design) are added here as their features arrive; the top level
// rejects unknown keys like every other level.
#include <optional>
#include <string>

#include "lib/model/actuator_spec.hpp"
#include "lib/model/platform_spec.hpp"

namespace sptune {

inline constexpr int kScenarioSchemaVersion = 1;

struct ScenarioSpec {
  int schema_version = kScenarioSchemaVersion;
  std::string name;
  std::string description;
  PlatformSpec platform;
  std::optional<RigidBodySpec> payload;  // rigid body fixed to the platform
  ActuatorSpec actuators;

  template <class V>
  void visit_fields(V& v) {
    v.field("schema_version", schema_version,
            {.description = "scenario format version",
             .bounds = Bounds::closed(kScenarioSchemaVersion, kScenarioSchemaVersion)});
    v.field("name", name, {.description = "short name, used in output folder names"});
    v.field("description", description, {.required = false});
    v.field("platform", platform);
    v.field("payload", payload, {.description = "rigid payload fixed to the platform (absent = none)"});
    v.field("actuators", actuators, {.required = false});
  }
};

}  // namespace sptune
