#include "optim/design_problem.hpp"

#include <algorithm>
#include <limits>

#include "lib/config/input_error.hpp"
#include "lib/control/controller_registry.hpp"
#include "optim/objective_catalogue.hpp"

namespace sptune {
namespace {

// A worker's simulator and its copy of the typed parameters, whose searched
// fields each candidate overwrites.
struct DesignWorkspace final : ga::ProblemWorkspace {
  ClosedLoopSimulator sim;
  std::unique_ptr<ControllerParameters> params;
};

}  // namespace

double CandidateResult::violation() const {
  double v = 0.0;
  for (double g : constraints) v += std::max(0.0, g);
  return v;
}

DesignProblem::DesignProblem(const DesignSpec& spec, const PreparedScenario& scenario, std::vector<std::size_t> cases,
                             std::uint64_t seed, std::string name)
    : spec_(spec), scenario_(scenario), cases_(std::move(cases)), seed_(seed), name_(std::move(name)), layout_(spec) {
  // Fail on bad parameter names or values before any simulation: build the
  // controller at both corners of the search box.
  std::vector<double> lo, hi;
  for (const auto& g : layout_.genes()) {
    lo.push_back(g.lower);
    hi.push_back(g.upper);
  }
  // The layout has read the parameters at the lower corner already.
  (void)layout_.typed_parameters()->make_controller(scenario_.nominal);
  (void)make_controller({spec_.controller, layout_.parameters(hi)}, scenario_.nominal, JsonPath{"", "/design"});
  // min_gain acts on a parameter the design gives or searches (not on a default).
  const nlohmann::json given = layout_.parameters(lo);
  for (const ConstraintSpec& c : spec_.constraints)
    if (c.type == "min_gain" && !given.contains(*c.param))
      throw InputError(JsonPath{"", "/design/constraints"}.where(), "min_gain: no parameter \"" + *c.param + "\"");
}

std::unique_ptr<ga::ProblemWorkspace> DesignProblem::make_workspace() const {
  auto ws = std::make_unique<DesignWorkspace>();
  ws->params = layout_.typed_parameters();
  return ws;
}

std::uint64_t DesignProblem::case_seed_of(std::size_t k) const { return case_seed(seed_, cases_[k]); }

CandidateResult DesignProblem::evaluate_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                                  std::vector<TraceRecorder>* traces) const {
  CandidateResult r = score_candidate(x, sim, traces);
  r.params = layout_.parameters(x);
  return r;
}

CandidateResult DesignProblem::score_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                               std::vector<TraceRecorder>* traces) const {
  const auto params = layout_.typed_parameters();
  layout_.apply(x, *params);
  return simulate(*params, sim, traces);
}

CandidateResult DesignProblem::evaluate_params(const nlohmann::json& params, ClosedLoopSimulator& sim,
                                               std::vector<TraceRecorder>* traces) const {
  CandidateResult r =
      simulate(*load_controller_parameters({spec_.controller, params}, JsonPath{"", "/design"}), sim, traces);
  r.params = params;
  return r;
}

CandidateResult DesignProblem::simulate(const ControllerParameters& params, ClosedLoopSimulator& sim,
                                        std::vector<TraceRecorder>* traces) const {
  CandidateResult r;
  const std::size_t m = spec_.objectives.size();
  r.objectives.assign(m, 0.0);
  double unfinished = 0.0, peak = 0.0;
  // One controller for all cases: the loop resets it at each case's first sample.
  const auto controller = params.make_controller(scenario_.nominal);
  for (std::size_t k = 0; k < cases_.size(); ++k) {
    const PreparedCase& c = scenario_.cases[cases_[k]];
    TraceRecorder* trace = traces ? &(*traces)[k] : nullptr;
    SimSummary s = sim.run(c.setup(scenario_.nominal), *controller, case_seed_of(k), trace);
    if (!s.ok()) unfinished += 1e-3 + (1.0 - s.stop_time / c.options.horizon);
    peak = std::max(peak, s.metrics.effort.peak_force);
    std::vector<double> values(m);
    for (std::size_t i = 0; i < m; ++i) values[i] = objective_value(spec_.objectives[i], s.metrics);
    for (std::size_t i = 0; i < m; ++i) aggregate_objective(spec_.objectives[i], values[i], cases_.size(), r.objectives[i]);
    r.per_case.push_back(std::move(values));
    r.summaries.push_back(std::move(s));
  }
  r.constraints.push_back(unfinished);
  for (const ConstraintSpec& c : spec_.constraints) {
    if (c.type == "max_peak_force") {
      r.constraints.push_back((peak - *c.limit) / *c.limit);
      continue;
    }
    // min_gain on the parameter as simulated (one value or six).
    const auto numbers = params.numbers(*c.param);
    if (!numbers)
      throw InputError(JsonPath{"", "/design/constraints"}.where(), "min_gain: no number parameter \"" + *c.param + "\"");
    const std::vector<double>& v = *numbers;
    double g = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < std::max(v.size(), c.bound->size()); ++i) {
      const double value = v[std::min(i, v.size() - 1)];
      const double bound = (*c.bound)[std::min(i, c.bound->size() - 1)];
      g = std::max(g, (bound - value) / bound);
    }
    r.constraints.push_back(g);
  }
  return r;
}

void DesignProblem::do_evaluate(std::span<const double> x, const ga::EvaluationContext& context,
                                std::span<double> objectives, std::span<double> constraints) const {
  auto* ws = static_cast<DesignWorkspace*>(context.workspace);
  std::unique_ptr<DesignWorkspace> local;
  if (!ws) {
    local.reset(static_cast<DesignWorkspace*>(make_workspace().release()));
    ws = local.get();
  }
  layout_.apply(x, *ws->params);
  const CandidateResult r = simulate(*ws->params, ws->sim);
  std::copy(r.objectives.begin(), r.objectives.end(), objectives.begin());
  std::copy(r.constraints.begin(), r.constraints.end(), constraints.begin());
}

std::vector<std::string> DesignProblem::objective_labels() const {
  std::vector<std::string> out;
  for (const auto& o : spec_.objectives) out.push_back(objective_label(o));
  return out;
}

std::vector<std::string> DesignProblem::constraint_labels() const {
  std::vector<std::string> out = {"no_divergence"};
  for (const auto& c : spec_.constraints) out.push_back(c.type == "min_gain" ? "min_gain " + *c.param : c.type);
  return out;
}

}  // namespace sptune
