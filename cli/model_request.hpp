#pragma once
// The request of `sptune model`: {"pose":[6], "rate":[6], "forces":[6],
// "payload":{...}} -> q, J, leg rates, M, Cv, G, acc and static forces. Apart
// from the command so the fuzz harness (tests/fuzz/) runs exactly this code.
#include <nlohmann/json.hpp>
#include <string>

#include "lib/scenario/scenario_spec.hpp"

namespace sptune::cli {

// Throws InputError naming `source` for a malformed request, an unreachable
// or singular pose, or a model evaluation that fails.
nlohmann::json evaluate_model_request(const ScenarioSpec& scenario, const nlohmann::json& request,
                                      const std::string& source);

}  // namespace sptune::cli
