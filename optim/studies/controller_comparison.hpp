#pragma once
// The common core of the controller studies: thesis controller presets run
// on the cases of one thesis scenario (in parallel, seeds fixed per case),
// their metrics kept as JSON and their traces as CSV for the figures.
#include <optional>
#include <string>
#include <vector>

#include "lib/scenario/prepared_scenario.hpp"
#include "optim/simulation_batch.hpp"
#include "optim/studies/study.hpp"

namespace sptune {

struct ComparedController {
  std::string label;   // short, used in file names: "tsmc"
  std::string preset;  // scenarios/thesis/controllers/<preset>.json, or what `spec` is
  std::vector<std::string> cases;  // case names to run it on (empty = all)
  std::optional<ControllerSpec> spec;  // a controller of the study's own (a GA-tuned one) instead of a preset
};

struct ComparisonRun {
  std::string label, preset, case_name;
  SimSummary summary;
  std::string trace_file;  // relative to the study folder; empty without a trace
  std::optional<TraceRecorder> trace;
};

struct ControllerComparison {
  std::vector<ComparisonRun> runs;
  const ComparisonRun& run(const std::string& label, const std::string& case_name) const;
};

struct ComparisonOptions {
  // Write trace-<label>-<case>.csv for each run: about 1000 rows, an odd
  // decimation so that a period-2 chatter shows.
  bool traces = true;
  double horizon = 0.0;  // s; positive: shortens every case (quick runs), 0: the cases' own
  // The plant is also evaluated this many times between control samples, so
  // a sampled sliding mode's ripple between them shows in the tables
  // (max_abs_error_fine beside max_abs_error).
  int intersample_points = 3;
  // And the leg forces' dominant frequency (effort.dominant_frequency).
  bool force_spectrum = true;
};

// Runs every controller on its cases.
ControllerComparison compare_controllers(const StudyContext& context, StudyResult& result,
                                         const PreparedScenario& scenario,
                                         const std::vector<ComparedController>& controllers,
                                         const ComparisonOptions& options = {});

// Per run: status and the metrics that the tables use, for study.json.
nlohmann::json comparison_details(const ControllerComparison& c);

// The largest translational error of a run, max over x, y, z of max |e| after
// the settling window, in mm: what the thesis' "bounded within ±x mm" means.
double max_translation_error_mm(const SimSummary& s);
// The same over the control samples and the intersamples (max_abs_error_fine).
double max_translation_error_fine_mm(const SimSummary& s);

// "Smooth" for a force claim: its variation per second (the chattering
// index) below this many times its peak, i.e. no full-amplitude swing faster
// than about 16 Hz (docs/reproduce.md).
inline constexpr double kSmoothChatteringPerPeak = 100.0;
double chattering_per_peak(const EffortMetrics& e);
// The comparison "<lhs> < kSmoothChatteringPerPeak", lhs a chattering_per_peak value.
ClaimComparison smooth_forces_rule(std::string what, std::string lhs);

// Where the intersample maximum exceeds the samples' by this factor, the
// tables say so beside it.
inline constexpr double kIntersampleRatioWorthSaying = 1.5;
// "0.81", or "0.81 (3.2× the samples')" past that factor.
std::string between_samples_cell(const SimSummary& s);

// Max |e| after the settling window per DOF (mm, mrad), the largest of x, y,
// z between the samples as well, peak force, chattering and the forces'
// dominant frequency: one row per run.
StudyTable max_error_table(const ControllerComparison& c, const std::string& title);

}  // namespace sptune
