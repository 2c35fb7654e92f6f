#pragma once
// A scenario turned into immutable models ready to simulate: the nominal
// model (no payload: what model-based controllers know) and, per case, the
// true plant, the trajectory and the simulation settings. Built once, shared
// read-only by every worker thread.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_spec.hpp"
#include "lib/sim/closed_loop.hpp"

namespace sptune {

struct PreparedCase {
  std::string name;
  Platform plant;
  std::unique_ptr<const Trajectory> trajectory;
  FrictionSpec friction;
  double disturbance_max = 0.0;
  double backlash_width = 0.0;
  std::optional<double> force_limit;
  SimOptions options;

  // The loop's view of this case; `nominal` is the sensor/IK geometry.
  SimulationSetup setup(const Platform& nominal) const;
};

struct PreparedScenario {
  Platform nominal;
  std::vector<PreparedCase> cases;
  const PreparedCase* find(const std::string& name) const;
  // The case named `name`; unknown: InputError at `where` with a suggestion.
  const PreparedCase& at(const std::string& name, const std::string& where) const;
};

// Throws InputError (naming `source` and the case path) on a bad case.
PreparedScenario prepare_scenario(const ScenarioSpec& spec, const std::string& source);
PreparedCase prepare_case(const ScenarioSpec& spec, const CaseSpec& c, const JsonPath& at);

// The seed of case `index` of a run with seed `seed` (SplitMix64 mixing, so
// neighbouring seeds and cases give unrelated streams).
std::uint64_t case_seed(std::uint64_t seed, std::size_t index);

}  // namespace sptune
