#pragma once
// A Monte-Carlo verification as a batch problem for the GA's evaluators
// (serial, OpenMP, MPI): one "individual" is one sample, its decision vector
// the uncertain values drawn for it beforehand and its seed the sample's
// seed, so a sample's result depends on nothing but those. Each sample runs
// every verified case, perturbed by the drawn values, with one controller;
// the "objectives" are the reported metrics aggregated over the cases and
// the "constraints" the cases' SimStatus codes (0 = completed).
#include <cstdint>
#include <string>
#include <vector>

#include "ga/problem.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "optim/verify/uncertainty_spec.hpp"

namespace sptune {

struct SampleOutcome {
  std::vector<double> metrics;     // aggregated over the cases
  std::vector<SimSummary> summaries;  // one per case
};

class VerificationProblem final : public ga::Problem {
 public:
  // `cases` index `scenario.cases`. Throws InputError (naming `source`) when
  // an uncertain parameter cannot act on a case or the controller cannot be built.
  VerificationProblem(const ScenarioSpec& scenario, std::string source, const UncertaintySpec& uncertainty,
                      std::vector<std::size_t> cases, ControllerSpec controller);

  std::string name() const override { return "verify " + scenario_.name; }
  std::vector<ga::Gene> genes() const override;
  std::size_t num_objectives() const override { return metrics_.size(); }
  std::size_t num_constraints() const override { return cases_.size(); }
  std::unique_ptr<ga::ProblemWorkspace> make_workspace() const override;

  // The uncertain parameters in application order, and one sample's values.
  const std::vector<std::string>& parameter_names() const { return names_; }
  std::vector<double> draw(std::uint64_t sample_seed) const;
  // The scenario one sample simulates: the verified cases with the values
  // applied, this controller, no design or uncertainty section. `sptune
  // simulate` of it with --seed sample_seed reruns the sample exactly.
  ScenarioSpec sample_scenario(std::span<const double> values) const;
  // The same without perturbation: the verified cases as the scenario has them.
  ScenarioSpec verified_scenario() const;
  SampleOutcome run_sample(std::span<const double> values, std::uint64_t sample_seed, ClosedLoopSimulator& sim,
                           std::vector<TraceRecorder>* traces = nullptr) const;

  const std::vector<ObjectiveSpec>& metrics() const { return metrics_; }
  std::vector<std::string> metric_labels() const;
  const std::vector<std::size_t>& cases() const { return cases_; }
  const ScenarioSpec& scenario() const { return scenario_; }
  const UncertaintySpec& uncertainty() const { return uncertainty_; }
  const ControllerSpec& controller() const { return controller_; }
  const Platform& nominal() const { return nominal_; }

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;

  ScenarioSpec scenario_;
  std::string source_;
  UncertaintySpec uncertainty_;
  std::vector<std::size_t> cases_;
  ControllerSpec controller_;
  std::shared_ptr<const ControllerParameters> params_;  // controller_, typed
  Platform nominal_;
  std::vector<std::string> names_;
  std::vector<ObjectiveSpec> metrics_;
};

// The seed of sample `index` of a verification with seed `seed`.
std::uint64_t sample_seed(std::uint64_t seed, std::size_t index);

}  // namespace sptune
