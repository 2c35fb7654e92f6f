#pragma once
// The `uncertainty` section of a scenario (docs/verify.md): the distributions
// `sptune verify` draws each sample's conditions from, the cases every sample
// runs, the metrics it reports, the limits beyond which a sample counts as a
// failure and the step of the gain sensitivity.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "optim/design_spec.hpp"
#include "optim/verify/distribution.hpp"

namespace sptune {

// A completed sample fails when the metric (worst over the cases and DOFs) exceeds `max`.
struct LimitSpec {
  std::string metric;
  std::vector<std::string> dofs = {"x", "y", "z"};
  double max = 0.0;

  template <class V>
  void visit_fields(V& v) {
    v.field("metric", metric, {.description = "metric from the objective catalogue (docs/design.md)"});
    v.field("dofs", dofs, {.description = "DOFs or sliding axes (max over them)", .required = false});
    v.field("max", max, {.description = "largest acceptable value, in the metric's unit"});
  }
  void check(const FieldChecker& c) const;
  ObjectiveSpec objective() const { return {metric, "worst", dofs}; }
};

struct UncertaintySpec {
  int samples = 1000;
  std::vector<std::string> cases;  // empty: every case of the scenario
  std::map<std::string, DistributionSpec> parameters;
  std::optional<std::vector<ObjectiveSpec>> metrics;  // default: default_verify_metrics()
  std::vector<LimitSpec> limits;
  double sensitivity_step = 0.1;  // relative change of each gain, +/-
  std::optional<double> target_failure_probability;  // warn when the 95 % upper bound exceeds it

  template <class V>
  void visit_fields(V& v) {
    v.field("samples", samples, {.description = "Monte-Carlo samples (--samples overrides)",
                                 .bounds = Bounds::closed(1, 10000000), .required = false});
    v.field("cases", cases, {.description = "cases every sample runs (default all)", .required = false});
    v.field("parameters", parameters, {.description = "uncertain parameter -> distribution (docs/verify.md)"});
    v.field("metrics", metrics, {.description = "metrics reported, aggregated over the cases (default worst: max and RMS error, "
                                                "chattering, peak force)"});
    v.field("limits", limits, {.description = "a completed sample beyond any of these fails", .required = false});
    v.field("sensitivity_step", sensitivity_step,
            {.description = "relative step of the one-at-a-time gain sensitivity (+/-)",
             .bounds = Bounds::closed(1e-4, 0.5), .required = false});
    v.field("target_failure_probability", target_failure_probability,
            {.description = "largest acceptable failure probability: a verification (and a design's out-of-sample "
                            "proof) warns when its 95 % Clopper-Pearson upper bound exceeds it",
             .bounds = {0.0, 1.0, true, true}});
  }
  void check(const FieldChecker& c) const;
  // Each distribution checked against its parameter's range (normal
  // truncation defaulted to it). Unknown names fail with a suggestion.
  void resolve(const FieldChecker& c);
  // Metrics then limits, without repeats: what each sample evaluates.
  std::vector<ObjectiveSpec> evaluated_metrics() const;
  // The uncertain parameters this section draws, in application order, and
  // one sample's values of them (one stream per sample seed).
  std::vector<std::string> parameter_names() const;
  std::vector<double> draw(std::uint64_t sample_seed) const;
};

std::vector<ObjectiveSpec> default_verify_metrics();

}  // namespace sptune
