#include "optim/design_proof.hpp"

#include <algorithm>
#include <optional>

#include "lib/config/number_text.hpp"
#include "optim/front_choice.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/verify/sample_statistics.hpp"
#include "optim/verify/verification_run.hpp"

namespace sptune {
namespace {

// Objective i's metric per design sample (worst over the sample's cases), over
// the samples whose every case finished.
std::vector<double> per_sample(const DesignProblem& problem, const CandidateResult& r, std::size_t i) {
  const std::size_t nc = problem.cases().size(), n = r.per_case.size() / nc;
  std::vector<double> out;
  for (std::size_t j = 0; j < n; ++j) {
    double worst = 0.0;
    bool finished = true;
    for (std::size_t k = 0; k < nc; ++k) {
      worst = std::max(worst, r.per_case[j * nc + k][i]);
      finished = finished && r.summaries[j * nc + k].ok();
    }
    if (finished) out.push_back(worst);
  }
  return out;
}

DesignProof prove_one(const DesignProblem& problem, const ScenarioSpec& scenario, const std::string& source,
                      const std::string& role, std::vector<double> x, const CandidateResult& in_sample,
                      const ProofOptions& o) {
  const DesignSamples& samples = *problem.samples();
  UncertaintySpec u = samples.uncertainty;
  // Each objective's metric, worst over a sample's cases, then the limits.
  std::vector<ObjectiveSpec> metrics;
  for (ObjectiveSpec m : problem.spec().objectives) {
    m.aggregate = "worst";
    m.p.reset();
    m.alpha.reset();
    metrics.push_back(m);
  }
  u.metrics = metrics;
  const VerificationProblem verification(scenario, source, u, problem.cases(),
                                         ControllerSpec{problem.spec().controller, problem.layout().parameters(x)});
  VerifyOptions vo;
  vo.samples = problem.spec().uncertainty->verify_samples;
  vo.seed = proof_seed(o.seed);
  vo.threads = o.threads;
  vo.sensitivity = false;
  const VerificationResult v = run_verification(verification, vo);

  DesignProof p;
  p.role = role;
  p.x = std::move(x);
  p.design_samples = static_cast<long>(samples.count());
  p.design_failures = static_cast<long>(in_sample.failures());
  p.samples = vo.samples;
  p.failures = v.failures;
  p.failure_interval = v.failure_interval;
  p.wall_seconds = v.wall_seconds;
  const auto labels = verification.metric_labels();
  for (std::size_t i = 0; i < metrics.size(); ++i) {
    ProofObjective po{labels[i], summarise(per_sample(problem, in_sample, i)).p95, v.statistics[i].p95};
    if (po.out_of_sample_p95 > o.overfit_ratio * po.in_sample_p95)
      p.warnings.push_back(po.label + ": the P95 over " + std::to_string(p.samples) + " fresh samples, " +
                           sig(po.out_of_sample_p95, 4) + ", exceeds the P95 over the " +
                           std::to_string(p.design_samples) + " design samples, " + sig(po.in_sample_p95, 4) + ", by " +
                           sig(100.0 * (po.out_of_sample_p95 / po.in_sample_p95 - 1.0), 3) +
                           " %: the design overfits its samples (draw more: design.uncertainty.samples)");
    p.objectives.push_back(std::move(po));
  }
  if (u.target_failure_probability && p.failure_interval[1] > *u.target_failure_probability)
    p.warnings.push_back("the failure probability's 95 % upper bound, " + sig(p.failure_interval[1], 3) +
                         ", exceeds the scenario's target_failure_probability " +
                         sig(*u.target_failure_probability, 3) + " (" + std::to_string(p.failures) + " of " +
                         std::to_string(p.samples) + " fresh samples failed)");
  return p;
}

}  // namespace

std::vector<DesignProof> prove_design(const DesignProblem& problem, const ScenarioSpec& scenario,
                                      const std::string& source, const DesignResult& result, const ProofOptions& o) {
  std::vector<DesignProof> out;
  if (!problem.samples() || result.front.empty()) return out;
  out.push_back(prove_one(problem, scenario, source, "final", result.final_x, result.final_result, o));
  // The knee of the front, when the final design is another point (a
  // preference, or the refinement moved it).
  std::vector<std::vector<double>> fronts;
  for (std::size_t i : result.front) {
    const auto f = result.ga.population.f(i);
    fronts.emplace_back(f.begin(), f.end());
  }
  const auto knee = result.ga.population.x(result.front[choose_point(fronts, std::nullopt)]);
  const std::vector<double> knee_x(knee.begin(), knee.end());
  if (knee_x != result.final_x) {
    ClosedLoopSimulator sim;
    out.push_back(prove_one(problem, scenario, source, "knee", knee_x, problem.score_candidate(knee_x, sim), o));
  }
  return out;
}

nlohmann::json proof_json(const DesignProof& p) {
  nlohmann::json objectives = nlohmann::json::array();
  for (const ProofObjective& o : p.objectives)
    objectives.push_back({{"metric", o.label}, {"in_sample_p95", o.in_sample_p95}, {"out_of_sample_p95", o.out_of_sample_p95}});
  return {{"design", p.role},
          {"x", p.x},
          {"design_samples", p.design_samples},
          {"design_sample_failures", p.design_failures},
          {"samples", p.samples},
          {"failures", p.failures},
          {"failure_probability", p.samples ? static_cast<double>(p.failures) / static_cast<double>(p.samples) : 0.0},
          {"failure_interval_95", p.failure_interval},
          {"objectives", objectives},
          {"warnings", p.warnings},
          {"wall_seconds", p.wall_seconds}};
}

std::string proof_summary(const DesignProof& p) {
  std::string s = "out of sample (" + p.role + " design, " + std::to_string(p.samples) + " fresh samples): " +
                  std::to_string(p.failures) + " failed, probability " +
                  sig(static_cast<double>(p.failures) / static_cast<double>(std::max(1L, p.samples)), 3) +
                  " [95 % CI " + sig(p.failure_interval[0], 3) + ", " + sig(p.failure_interval[1], 3) + "]; in sample " +
                  std::to_string(p.design_failures) + " of " + std::to_string(p.design_samples) + " failed\n";
  for (const ProofObjective& o : p.objectives)
    s += "  P95 " + o.label + ": " + sig(o.in_sample_p95, 4) + " in sample, " + sig(o.out_of_sample_p95, 4) +
         " out of sample\n";
  if (!s.empty()) s.pop_back();
  return s;
}

}  // namespace sptune
