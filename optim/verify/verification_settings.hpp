#pragma once
// The uncertainty section a verification runs with and the overrides of
// `sptune verify` (and sptune.verify in Python): another sample count, and a
// fixed computation delay that replaces any delay distribution and is
// written into the scenario, so the nominal run and the sensitivity see it.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lib/scenario/scenario_spec.hpp"
#include "optim/verify/uncertainty_spec.hpp"

namespace sptune {

struct VerificationOverrides {
  std::optional<long> samples;
  std::optional<int> delay;
  // Another uncertainty section than the scenario's, and the file it came from.
  std::optional<nlohmann::json> uncertainty;
  std::string uncertainty_source;
};

// Throws InputError: no uncertainty section anywhere, samples < 1, a delay
// outside [0, kMaxComputationDelay]. `at` is set to where the section lies.
UncertaintySpec verification_uncertainty(ScenarioSpec& spec, const std::string& source,
                                         const VerificationOverrides& overrides, JsonPath& at);

}  // namespace sptune
