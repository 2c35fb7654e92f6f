#pragma once
// A design as an optimisation problem for the GA: one candidate = one set of
// controller gains, scored by simulating every design case with them -- or,
// with design samples (design_samples.hpp), every case under every sample.
// Objectives are aggregated over those simulations (objective_aggregate.hpp);
// constraints are "every simulation finished" (no divergence) plus the
// design's own (gain floors, force, chattering and step limits, a largest
// failure rate of the samples). All simulations use fixed seeds and the
// samples are drawn once (common random numbers), so a candidate's score is a
// function of its gains alone and candidates are compared under the same
// conditions.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ga/problem.hpp"
#include "lib/scenario/prepared_scenario.hpp"
#include "optim/design_samples.hpp"
#include "optim/design_spec.hpp"
#include "optim/gain_layout.hpp"

namespace sptune {

struct CandidateResult {
  nlohmann::json params;                          // the controller parameters simulated
  std::vector<double> objectives;                 // aggregated over the simulations
  std::vector<double> constraints;                // g <= 0 satisfied; [0] = divergence
  // One entry per simulation: each case, or with design samples each case
  // under each sample, sample-major (entry j * cases + k).
  std::vector<std::vector<double>> per_case;      // objective values
  std::vector<SimSummary> summaries;
  std::vector<bool> sample_failed;                // with design samples: did not finish, or beyond a limit
  double violation() const;
  std::size_t failures() const;
};

class DesignProblem final : public ga::Problem {
 public:
  // `cases` are indices into `scenario.cases`. Throws InputError when the
  // controller cannot be built from the base parameters.
  // `samples` are the design's sampled conditions, required when the spec has
  // an `uncertainty` section; `source` names the scenario file in errors.
  DesignProblem(const DesignSpec& spec, const PreparedScenario& scenario, std::vector<std::size_t> cases,
                std::uint64_t seed, std::string name, std::optional<DesignSamples> samples = std::nullopt,
                std::string source = "");

  std::string name() const override { return name_; }
  std::vector<ga::Gene> genes() const override { return layout_.genes(); }
  std::size_t num_objectives() const override { return spec_.objectives.size(); }
  std::size_t num_constraints() const override { return 1 + spec_.constraints.size(); }
  std::unique_ptr<ga::ProblemWorkspace> make_workspace() const override;
  // One part per simulation (simulated_case order): an MPI farm hands out a
  // candidate's cases and samples to different workers.
  std::size_t num_parts() const override { return simulation_count(); }
  std::size_t part_size() const override;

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
  // The design cases as the scenario gives them, without the design samples,
  // with their traces (one per case): what the plots of a design show.
  CandidateResult evaluate_cases(std::span<const double> x, ClosedLoopSimulator& sim,
                                 std::vector<TraceRecorder>& traces) const;
  // Objectives of each design case, aggregated over the samples, and the
  // first status of its simulations that is not `completed`.
  std::vector<std::pair<std::vector<double>, SimStatus>> objectives_per_case(const CandidateResult& r) const;

  const GainLayout& layout() const { return layout_; }
  const PreparedScenario& scenario() const { return scenario_; }
  const DesignSpec& spec() const { return spec_; }
  const std::vector<std::size_t>& cases() const { return cases_; }
  const std::optional<DesignSamples>& samples() const { return samples_; }
  std::vector<std::string> objective_labels() const;
  std::vector<std::string> constraint_labels() const;
  std::uint64_t case_seed_of(std::size_t k) const;
  // The simulations of one candidate: each case, or each case under each
  // design sample (sample-major), with the case and seed each runs with.
  std::size_t simulation_count() const;
  const PreparedCase& simulated_case(std::size_t i) const;
  // The typed parameters of the candidate x (the base with x's genes written).
  std::unique_ptr<ControllerParameters> typed_at(std::span<const double> x) const;
  std::uint64_t simulation_seed(std::size_t i) const { return case_seed_of(i % cases_.size()); }

 private:
  void do_evaluate(std::span<const double> x, const ga::EvaluationContext& context, std::span<double> objectives,
                   std::span<double> constraints) const override;
  void do_evaluate_part(std::span<const double> x, const ga::EvaluationContext& context, std::size_t part,
                        std::span<double> values) const override;
  void do_combine_parts(std::span<const double> x, std::span<const double> values, std::span<double> objectives,
                        std::span<double> constraints) const override;
  // What the objectives and constraints need of one simulation (of design case k), and
  // their aggregation over every simulation's record (simulated_case order): the
  // same code for a whole candidate and for one combined from its parts.
  static constexpr std::size_t kRecordFixedFields = 5;  // before the step limits
  struct Aggregate {
    std::vector<double> objectives, constraints;
    std::vector<bool> sample_failed;
    std::vector<std::vector<double>> rows;  // each simulation's objective values
  };
  std::size_t limit_count() const;
  void record(std::size_t k, const SimSummary& s, const PreparedCase& c, bool sampled, std::span<double> out) const;
  // `params` (the simulated parameters) is read by min_gain constraints only.
  Aggregate aggregate(const ControllerParameters* params, std::span<const double> records, bool sampled) const;
  // Objectives, constraints and summaries of one parameter set (no params
  // JSON): over the design samples unless `as_given`.
  CandidateResult simulate(const ControllerParameters& params, ClosedLoopSimulator& sim,
                           std::vector<TraceRecorder>* traces = nullptr, bool as_given = false) const;
  // For each constraint, the design cases it acts on; throws InputError
  // (naming `source`) for a step limit on a case without step analysis.
  std::vector<std::vector<bool>> constraint_cases(const std::string& source) const;

  DesignSpec spec_;
  const PreparedScenario& scenario_;
  std::vector<std::size_t> cases_;
  std::uint64_t seed_;
  std::string name_;
  GainLayout layout_;
  std::optional<DesignSamples> samples_;
  std::vector<std::vector<bool>> constraint_cases_;  // step limits: which design cases they act on
  bool rate_limited_ = false;
  bool has_min_gain_ = false;  // a max_failure_rate constraint judges the samples that did not finish
};

}  // namespace sptune
