#pragma once
// The out-of-sample proof of a sampled design (docs/design.md): after the GA
// and the refinement, the final design -- and the knee of the front when that
// is another point -- is put through `sptune verify` on fresh draws of the
// scenario's uncertainty section (a seed stream disjoint from the design
// samples'), with the failures judged as verify judges them. Beside the
// failure probability and its Clopper-Pearson interval it sets each
// objective's P95 over the design samples against its P95 over the fresh
// ones, and warns when the design overfits its samples or misses the
// scenario's target.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/design_run.hpp"

namespace sptune {

struct ProofObjective {
  std::string label;            // the objective's metric, worst over the cases of a sample
  double in_sample_p95 = 0.0;   // over the design samples that finished
  double out_of_sample_p95 = 0.0;
};

struct DesignProof {
  std::string role;             // "final" | "knee"
  std::vector<double> x;
  long design_samples = 0, design_failures = 0;
  long samples = 0, failures = 0;  // out of sample
  std::array<double, 2> failure_interval{};  // 95 % Clopper-Pearson
  std::vector<ProofObjective> objectives;
  std::vector<std::string> warnings;
  double wall_seconds = 0.0;
};

struct ProofOptions {
  std::uint64_t seed = 1;  // the design run's: the proof's draws come from proof_seed(seed)
  int threads = 0;
  double overfit_ratio = 1.2;  // warn when an out-of-sample P95 exceeds the in-sample one by more
};

// Empty when the design has no samples. `scenario` and `source` are the
// design's scenario (the uncertainty section the samples came from).
std::vector<DesignProof> prove_design(const DesignProblem& problem, const ScenarioSpec& scenario,
                                      const std::string& source, const DesignResult& result,
                                      const ProofOptions& options);

nlohmann::json proof_json(const DesignProof& proof);
// A few console lines: the failure probability, the P95s, the warnings.
std::string proof_summary(const DesignProof& proof);

}  // namespace sptune
