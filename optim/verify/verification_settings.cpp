#include "optim/verify/verification_settings.hpp"

#include <algorithm>

#include "lib/config/input_error.hpp"
#include "lib/config/json_loader.hpp"

namespace sptune {

UncertaintySpec verification_uncertainty(ScenarioSpec& spec, const std::string& source,
                                         const VerificationOverrides& overrides, JsonPath& at) {
  if (overrides.samples && *overrides.samples < 1)
    throw InputError("--samples", "must be at least 1 (got " + std::to_string(*overrides.samples) + ")");
  UncertaintySpec u;
  if (overrides.uncertainty) {
    at = JsonPath{overrides.uncertainty_source, ""};
    u = load_from_json<UncertaintySpec>(*overrides.uncertainty, at);
  } else if (spec.uncertainty) {
    at = JsonPath{source, "/uncertainty"};
    u = load_from_json<UncertaintySpec>(*spec.uncertainty, at);
  } else {
    throw InputError(JsonPath{source, ""}.where(),
                     "the scenario has no \"uncertainty\" section: add one or give it with --uncertainty FILE "
                     "(docs/verify.md)");
  }
  if (overrides.samples) u.samples = static_cast<int>(std::min<long>(*overrides.samples, 10000000));
  if (overrides.delay) {
    if (*overrides.delay < 0 || *overrides.delay > kMaxComputationDelay)
      throw InputError("--delay", "must lie in [0, " + std::to_string(kMaxComputationDelay) + "] samples");
    spec.simulation.computation_delay = *overrides.delay;
    for (CaseSpec& c : spec.cases) c.computation_delay.reset();
    u.parameters.erase("computation_delay");
  }
  return u;
}

}  // namespace sptune
