#pragma once
// A design as an optimisation problem for the GA: one candidate = one set of
// controller gains, scored by simulating every design case with them.
// Objectives are aggregated over the cases (worst or mean); constraints are
// "every case finished" (no divergence) plus the design's own (gain floors,
// force limits). All cases use fixed seeds (common random numbers), so a
// candidate's score is a function of its gains alone and candidates are
// compared under the same disturbances.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ga/problem.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "optim/design_spec.hpp"
#include "optim/gain_layout.hpp"

namespace sptune {

struct CandidateResult {
  nlohmann::json params;                          // the controller parameters simulated
  std::vector<double> objectives;                 // aggregated over cases
  std::vector<double> constraints;                // g <= 0 satisfied; [0] = divergence
  std::vector<std::vector<double>> per_case;      // objectives of each case
  std::vector<SimSummary> summaries;              // one per case
  double violation() const;
};

class DesignProblem final : public ga::Problem {
 public:
  // `cases` are indices into `scenario.cases`. Throws InputError when the
  // controller cannot be built from the base parameters.
  DesignProblem(const DesignSpec& spec, const PreparedScenario& scenario, std::vector<std::size_t> cases,
                std::uint64_t seed, std::string name);

  std::string name() const override { return name_; }
  std::vector<ga::Gene> genes() const override { return layout_.genes(); }
  std::size_t num_objectives() const override { return spec_.objectives.size(); }
  std::size_t num_constraints() const override { return 1 + spec_.constraints.size(); }
  std::unique_ptr<ga::ProblemWorkspace> make_workspace() const override;

  // The full record of one candidate; `traces` (one per case, may be null)
  // receive the simulations' traces.
  CandidateResult evaluate_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                     std::vector<TraceRecorder>* traces = nullptr) const;
  // The same without the written parameters (`params` stays null): what a
  // search needs of the candidates it does not keep.
  CandidateResult score_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                  std::vector<TraceRecorder>* traces = nullptr) const;
  // The same for a full parameter set (e.g. the base design, which need not
  // lie in the search space).
  CandidateResult evaluate_params(const nlohmann::json& params, ClosedLoopSimulator& sim,
                                  std::vector<TraceRecorder>* traces = nullptr) const;

  const GainLayout& layout() const { return layout_; }
  const PreparedScenario& scenario() const { return scenario_; }
  const DesignSpec& spec() const { return spec_; }
  const std::vector<std::size_t>& cases() const { return cases_; }
  std::vector<std::string> objective_labels() const;
  std::vector<std::string> constraint_labels() const;
  std::uint64_t case_seed_of(std::size_t k) const;

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
  // Objectives, constraints and summaries of one parameter set (no params JSON).
  CandidateResult simulate(const ControllerParameters& params, ClosedLoopSimulator& sim,
                           std::vector<TraceRecorder>* traces = nullptr) const;

  DesignSpec spec_;
  const PreparedScenario& scenario_;
  std::vector<std::size_t> cases_;
  std::uint64_t seed_;
  std::string name_;
  GainLayout layout_;
};

}  // namespace sptune
