#include "optim/scenario_check.hpp"

#include <algorithm>

#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/case_selection.hpp"
#include "lib/scenario/plausibility.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "optim/design_problem.hpp"
#include "optim/verify/verification_problem.hpp"

namespace sptune {

ScenarioCheck check_scenario(const ScenarioSpec& s, const std::string& source) {
  ScenarioCheck out;
  (void)Platform::from_spec(s.platform, s.payload);  // the model builds from it
  out.checked.push_back("platform");
  s.simulation.validate();
  const PreparedScenario prepared = prepare_scenario(s, source);  // every case: trajectory, payload, options
  out.checked.push_back(std::to_string(prepared.cases.size()) + " case(s)");
  for (const PlausibilityNote& n : check_plausibility(prepared, source)) out.warnings.push_back(n.where + ": " + n.message);
  out.checked.push_back("plausibility");
  if (s.controller) {
    (void)make_controller(*s.controller, prepared.nominal, JsonPath{source, "/controller"});
    out.checked.push_back("controller " + s.controller->type);
  }
  std::optional<ControllerSpec> designed;
  if (s.design) {
    DesignSpec design = load_from_json<DesignSpec>(*s.design, JsonPath{source, "/design"});
    const auto cases = case_indices(s, design.cases, JsonPath{source, "/design/cases"}, "the design needs at least one case");
    // The checks of the samples, not their number: two draws prepare like a thousand.
    if (design.uncertainty) design.uncertainty->samples = std::min(design.uncertainty->samples, 2);
    const DesignProblem problem(design, prepared, cases, 1, s.name, draw_design_samples(s, source, design, cases, 1),
                                source);
    out.checked.push_back("design: " + std::to_string(problem.genes().size()) + " gene(s), " +
                          std::to_string(problem.num_objectives()) + " objective(s), " +
                          std::to_string(problem.num_constraints() - 1) + " constraint(s)");
    // The design's parameters in full (design.params may leave a searched gain out).
    designed = ControllerSpec{design.controller, problem.layout().parameters(problem.layout().lower_corner())};
  }
  if (s.uncertainty) {
    const JsonPath at{source, "/uncertainty"};
    const UncertaintySpec u = load_from_json<UncertaintySpec>(*s.uncertainty, at);
    const auto cases = case_indices(s, u.cases, at.key("cases"), "the scenario has no cases to verify");
    // verify needs a controller: the scenario's, else the design's (at its lower corner).
    if (s.controller || designed) {
      const VerificationProblem problem(s, source, u, cases, s.controller ? *s.controller : *designed);
      out.checked.push_back("uncertainty: " + std::to_string(problem.parameter_names().size()) + " parameter(s)");
    } else {
      out.checked.push_back("uncertainty: " + std::to_string(u.parameters.size()) + " parameter(s) (no controller to verify)");
    }
  }
  return out;
}

}  // namespace sptune
