#pragma once
// `sptune verify`'s computation: draw every sample's values and seed on the
// calling thread, evaluate the samples in chunks on a batch evaluator (results
// stored by sample index, so they do not depend on the thread count), then
// summarise: statistics per metric, failures with their Clopper-Pearson
// interval, the worst sample, and the one-at-a-time gain sensitivity.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ga/evaluator.hpp"
#include "optim/verify/sample_statistics.hpp"
#include "optim/verify/verification_problem.hpp"

namespace sptune {

struct VerifyOptions {
  long samples = 1000;
  std::uint64_t seed = 1;
  int threads = 0;                      // OpenMP evaluator when `evaluator` is null
  ga::Evaluator* evaluator = nullptr;   // e.g. MPI; null: OpenMP with `threads`
  std::size_t batch = 50;               // samples per batch (the progress line's step); results do not depend on it
  bool sensitivity = true;
  std::function<void(long done, long total)> on_progress;  // after each chunk (may be empty)
};

struct SampleRecord {
  std::uint64_t seed = 0;
  std::vector<double> values;      // the uncertain parameters, in parameter_names() order
  std::vector<double> metrics;
  std::vector<SimStatus> statuses;  // per case
  bool failed = false;
  std::string failure;  // "" or why: "loaded_200kg: diverged", "max_error[x,y,z] = 0.0061 > 0.005"

  // The first case's status that is not `completed`, else `completed`.
  SimStatus status() const {
    for (SimStatus st : statuses)
      if (st != SimStatus::completed) return st;
    return SimStatus::completed;
  }
  bool finished() const { return status() == SimStatus::completed; }
};

struct GainSensitivity {
  std::string gain;
  std::vector<double> elasticity;     // per metric: (J+ - J-) / (2 step J0); NaN when undefined
  double rank_key = 0.0;              // max |elasticity| over the metrics
};

struct VerificationResult {
  std::vector<SampleRecord> samples;
  std::vector<SampleStatistics> statistics;  // per metric, over the completed samples
  long failures = 0;
  long completed = 0;  // samples whose every case finished
  std::array<double, 2> failure_interval{};  // 95 % Clopper-Pearson
  std::size_t worst = 0;                      // index into samples
  std::string worst_reason;
  std::vector<double> nominal_metrics;        // the unperturbed cases with the verification seed
  std::vector<GainSensitivity> sensitivity;   // ranked, most sensitive first
  double step = 0.0;
  double wall_seconds = 0.0;
};

VerificationResult run_verification(const VerificationProblem& problem, const VerifyOptions& options);

// The gains the sensitivity varies: the design section's searched parameters
// when the scenario designs this controller type, else every numeric parameter.
std::vector<std::string> sensitivity_gains(const ScenarioSpec& scenario, const ControllerSpec& controller);

}  // namespace sptune
