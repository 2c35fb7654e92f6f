#include "optim/verify/verification_problem.hpp"

#include <cfloat>

#include "lib/config/input_error.hpp"
#include "optim/objective_aggregate.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/verify/uncertain_parameter.hpp"

namespace sptune {
namespace {

struct VerificationWorkspace final : ga::ProblemWorkspace {
  ClosedLoopSimulator sim;
};

}  // namespace

std::uint64_t sample_seed(std::uint64_t seed, std::size_t index) {
  // Not case_seed(seed, index) itself: a sample's case 0 then uses case_seed(that, 0).
  return case_seed(seed ^ 0x243f6a8885a308d3ULL, index);
}

VerificationProblem::VerificationProblem(const ScenarioSpec& scenario, std::string source,
                                         const UncertaintySpec& uncertainty, std::vector<std::size_t> cases,
                                         ControllerSpec controller)
    : scenario_(scenario),
      source_(std::move(source)),
      uncertainty_(uncertainty),
      cases_(std::move(cases)),
      controller_(std::move(controller)),
      nominal_(Platform::from_spec(scenario.platform)),
      metrics_(uncertainty.evaluated_metrics()) {
  // Held parsed in uncertainty_, so not copied into every sample's scenario.
  // The design section stays: the sensitivity varies its searched gains.
  scenario_.uncertainty.reset();
  names_ = uncertainty_.parameter_names();
  const JsonPath at{source_, "/uncertainty/parameters"};
  for (const std::string& n : names_) {
    if (n != "noise_std" && n != "quantum") continue;
    for (std::size_t i : cases_) {
      const CaseSpec& c = scenario_.cases[i];
      const MeasurementMode mode = c.measurement ? c.measurement->mode : scenario_.simulation.measurement.mode;
      if (mode == MeasurementMode::ideal)
        throw InputError(at.key(n).where(), "case \"" + c.name +
                                                "\" measures the true pose (measurement mode ideal): sensor noise "
                                                "and resolution act on leg sensors (mode legs, legs_nn, legs_hybrid)");
    }
  }
  // Typed once (bad gains fail before any run), shared read-only by the workers.
  params_ = load_controller_parameters(controller_, JsonPath{source_, "/controller"});
  // Every case must prepare at both ends of every distribution's support.
  std::vector<double> lo, hi;
  for (const std::string& n : names_) {
    const DistributionSpec& d = uncertainty_.parameters.at(n);
    lo.push_back(std::isfinite(d.lowest()) ? d.lowest() : find_uncertain_parameter(n)->lower);
    hi.push_back(std::isfinite(d.highest()) ? d.highest() : find_uncertain_parameter(n)->upper);
  }
  for (const auto* v : {&lo, &hi}) {
    const ScenarioSpec s = sample_scenario(*v);
    for (std::size_t k = 0; k < s.cases.size(); ++k) {
      try {
        (void)prepare_case(s, s.cases[k], JsonPath{source_, "/cases/" + std::to_string(cases_[k])});
      } catch (const InputError& e) {
        throw InputError(JsonPath{source_, "/uncertainty/parameters"}.where(),
                         std::string("at the ends of the distributions: ") + e.what());
      }
    }
  }
}

std::vector<ga::Gene> VerificationProblem::genes() const {
  std::vector<ga::Gene> g;
  for (const std::string& n : names_) {
    const DistributionSpec& d = uncertainty_.parameters.at(n);
    g.push_back({std::isfinite(d.lowest()) ? d.lowest() : -DBL_MAX, std::isfinite(d.highest()) ? d.highest() : DBL_MAX,
                 ga::GeneKind::real});
  }
  return g;
}

std::unique_ptr<ga::ProblemWorkspace> VerificationProblem::make_workspace() const {
  return std::make_unique<VerificationWorkspace>();
}

std::vector<double> VerificationProblem::draw(std::uint64_t seed) const { return uncertainty_.draw(seed); }

ScenarioSpec VerificationProblem::verified_scenario() const {
  ScenarioSpec s = scenario_;
  s.cases.clear();
  for (std::size_t i : cases_) s.cases.push_back(scenario_.cases[i]);
  s.controller = controller_;
  s.design.reset();
  s.uncertainty.reset();
  return s;
}

ScenarioSpec VerificationProblem::sample_scenario(std::span<const double> values) const {
  ScenarioSpec s = verified_scenario();
  for (CaseSpec& c : s.cases)
    for (std::size_t j = 0; j < names_.size(); ++j) apply_uncertain_value(scenario_, c, names_[j], values[j]);
  return s;
}

std::vector<std::string> VerificationProblem::metric_labels() const {
  std::vector<std::string> out;
  for (const auto& m : metrics_) out.push_back(objective_label(m));
  return out;
}

SampleOutcome VerificationProblem::run_sample(std::span<const double> values, std::uint64_t seed,
                                              ClosedLoopSimulator& sim, std::vector<TraceRecorder>* traces) const {
  const ScenarioSpec s = sample_scenario(values);
  SampleOutcome out;
  std::vector<std::vector<double>> rows;
  // One controller for the sample's cases: the loop resets it at each case's first sample.
  const auto controller = params_->make_controller(nominal_);
  for (std::size_t k = 0; k < s.cases.size(); ++k) {
    const PreparedCase c = prepare_case(s, s.cases[k], JsonPath{source_, "/cases/" + std::to_string(cases_[k])});
    SimSummary r = sim.run(c.setup(nominal_), *controller, case_seed(seed, k), traces ? &(*traces)[k] : nullptr);
    std::vector<double>& row = rows.emplace_back();
    for (const ObjectiveSpec& m : metrics_) row.push_back(objective_value(m, r.metrics));
    out.summaries.push_back(std::move(r));
  }
  out.metrics = aggregate_rows(metrics_, rows);
  return out;
}

void VerificationProblem::do_evaluate(std::span<const double> x, const ga::EvaluationContext& context,
                                      std::span<double> objectives, std::span<double> constraints) const {
  auto& ws = static_cast<VerificationWorkspace&>(*context.workspace);
  const SampleOutcome o = run_sample(x, context.seed, ws.sim);
  for (std::size_t i = 0; i < metrics_.size(); ++i) objectives[i] = o.metrics[i];
  for (std::size_t k = 0; k < o.summaries.size(); ++k) constraints[k] = static_cast<double>(o.summaries[k].status);
}

}  // namespace sptune
