#pragma once
// The platform the harnesses that need one run on: the embedded thesis
// platform, the CLI's default (`fk`, `model`, `simulate -c` without a scenario).
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::fuzz {

inline const ScenarioSpec& thesis_scenario() {
  static const ScenarioSpec scenario = embedded_scenario("platform");
  return scenario;
}

inline const Platform& thesis_platform() {
  static const Platform platform = Platform::from_spec(thesis_scenario().platform, thesis_scenario().payload);
  return platform;
}

}  // namespace sptune::fuzz
