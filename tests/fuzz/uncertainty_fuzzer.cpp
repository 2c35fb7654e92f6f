// An uncertainty file as `verify --uncertainty FILE` reads it, against the
// embedded verify scenario (thesis/verify_task_ismc.json): the document, the
// distributions, the cases, and the verification problem built from them
// (which prepares every case at both ends of every distribution).
#include "cli/simulation_runner.hpp"
#include "lib/config/json_file.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/verify/uncertainty_spec.hpp"
#include "optim/verify/verification_problem.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ScenarioSpec scenario = embedded_scenario("verify");
  static const std::string scenario_source = embedded_scenario_source("verify");
  return fuzz::only_input_errors([&] {
    const std::string source = "fuzz-uncertainty.json";
    const JsonPath at{source, ""};
    const auto u = load_from_json<UncertaintySpec>(parse_json_text(fuzz::as_text(data, size), source), at);
    const auto cases = case_indices(scenario, u.cases, at.key("cases"), "no cases");
    const VerificationProblem problem(scenario, scenario_source, u, cases, *scenario.controller);
    (void)problem.genes();
  });
}
