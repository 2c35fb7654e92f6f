// A scenario file as `validate`, `simulate`, `design` and `verify` read it:
// the document, the model, the prepared cases, the design section and its
// problem, the uncertainty section and its problem, and then, with the
// scenario's controller, the first few samples of every case (simulated to
// at most five control periods): any bytes give a result or the project's
// input error, never a crash or a hang.
#include <algorithm>

#include "cli/simulation_runner.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/model/platform.hpp"
#include "lib/sim/closed_loop.hpp"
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
    PreparedScenario prepared = prepare_scenario(s, source);
    if (s.controller) {
      ClosedLoopSimulator sim;
      for (std::size_t k = 0; k < prepared.cases.size() && k < 4; ++k) {
        PreparedCase& c = prepared.cases[k];
        // A few samples, each of bounded cost: a legitimately slow setting
        // (a million RK4 steps per sample, CVODE at extreme tolerances) is not a hang.
        const IntegratorSpec& integrator = c.options.integrator;
        if (integrator.method != IntegratorMethod::rk4 || c.options.sample_period > 1000 * integrator.rk4_max_step)
          continue;
        c.options.horizon = std::min(c.options.horizon, 5.0 * c.options.sample_period);
        c.options.intersample_points = std::min(c.options.intersample_points, 10);
        auto controller = make_controller(*s.controller, prepared.nominal, JsonPath{source, "/controller"});
        (void)sim.run(c.setup(prepared.nominal), *controller, case_seed(1, k));
      }
    }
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
