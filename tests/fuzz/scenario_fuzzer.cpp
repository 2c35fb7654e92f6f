// A scenario file as `validate`, `simulate`, `design` and `verify` read it,
// up to the point where they start simulating: the document, the model, the
// prepared cases, the design section and its problem, the uncertainty
// section and its problem.
#include <algorithm>

#include "cli/simulation_runner.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/design_problem.hpp"
#include "optim/design_spec.hpp"
#include "optim/verify/uncertainty_spec.hpp"
#include "optim/verify/verification_problem.hpp"
#include "tests/fuzz/only_input_errors.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::only_input_errors([&] {
    const std::string source = "fuzz-scenario.json";
    const ScenarioSpec s = load_scenario(parse_json_text(fuzz::as_text(data, size), source), source);
    (void)Platform::from_spec(s.platform, s.payload);  // validate
    const PreparedScenario prepared = prepare_scenario(s, source);
    if (s.design) {
      DesignSpec design = load_from_json<DesignSpec>(*s.design, JsonPath{source, "/design"});
      const auto cases = case_indices(s, design.cases, JsonPath{source, "/design/cases"}, "no cases");
      if (design.uncertainty) design.uncertainty->samples = std::min(design.uncertainty->samples, 3);  // the checks, not the size
      const DesignProblem problem(design, prepared, cases, 1, s.name, draw_design_samples(s, source, design, cases, 1),
                                  source);
      (void)problem.genes();
    }
    if (s.uncertainty && s.controller) {
      const JsonPath at{source, "/uncertainty"};
      const auto u = load_from_json<UncertaintySpec>(*s.uncertainty, at);
      const auto cases = case_indices(s, u.cases, at.key("cases"), "no cases");
      const VerificationProblem problem(s, source, u, cases, *s.controller);
      (void)problem.genes();
    }
  });
}
