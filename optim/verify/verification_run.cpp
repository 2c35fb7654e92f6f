#include "optim/verify/verification_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ga/openmp_evaluator.hpp"
#include "lib/config/number_text.hpp"
#include "optim/simulation_batch.hpp"
#include "optim/objective_aggregate.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/verify/clopper_pearson.hpp"

namespace sptune {

std::vector<std::string> sensitivity_gains(const ScenarioSpec& scenario, const ControllerSpec& controller) {
  std::vector<std::string> out;
  if (scenario.design && scenario.design->is_object() && scenario.design->value("controller", "") == controller.type &&
      scenario.design->contains("search") && (*scenario.design)["search"].is_object()) {
    for (auto it = (*scenario.design)["search"].begin(); it != (*scenario.design)["search"].end(); ++it)
      if (controller.params.contains(it.key())) out.push_back(it.key());
    if (!out.empty()) return out;
  }
  for (auto it = controller.params.begin(); it != controller.params.end(); ++it) {
    const auto& v = it.value();
    const bool numeric = v.is_number() || (v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [](const auto& e) {
                                             return e.is_number();
                                           }));
    if (numeric && !v.is_boolean()) out.push_back(it.key());
  }
  return out;
}

VerificationResult run_verification(const VerificationProblem& problem, const VerifyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  VerificationResult r;
  const std::size_t n = static_cast<std::size_t>(o.samples), d = problem.parameter_names().size();
  const std::size_t m = problem.num_objectives(), nc = problem.num_constraints();
  ga::OpenMpEvaluator openmp(o.threads);
  ga::Evaluator& evaluator = o.evaluator ? *o.evaluator : openmp;

  r.samples.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    r.samples[j].seed = sample_seed(o.seed, j);
    r.samples[j].values = problem.draw(r.samples[j].seed);
  }
  const std::size_t chunk = std::max<std::size_t>(1, o.batch);
  for (std::size_t first = 0; first < n; first += chunk) {
    const std::size_t count = std::min(chunk, n - first);
    ga::EvaluationBatch batch;
    batch.dimension = d;
    batch.generation = first / chunk;
    batch.first_index = 0;
    for (std::size_t j = first; j < first + count; ++j) {
      batch.decisions.insert(batch.decisions.end(), r.samples[j].values.begin(), r.samples[j].values.end());
      batch.seeds.push_back(r.samples[j].seed);
    }
    ga::EvaluationResults results;
    results.resize(count, m, nc);
    evaluator.evaluate(problem, batch, results);
    for (std::size_t i = 0; i < count; ++i) {
      SampleRecord& s = r.samples[first + i];
      const auto f = results.f(i), g = results.g(i);
      s.metrics.assign(f.begin(), f.end());
      for (double code : g) s.statuses.push_back(static_cast<SimStatus>(static_cast<int>(code)));
    }
    if (o.on_progress) o.on_progress(static_cast<long>(first + count), o.samples);
  }

  const auto labels = problem.metric_labels();
  const auto& limits = problem.uncertainty().limits;
  std::vector<std::size_t> limit_column;  // each limit's metric among the evaluated ones
  for (const LimitSpec& l : limits)
    limit_column.push_back(static_cast<std::size_t>(
        std::find(labels.begin(), labels.end(), objective_label(l.objective())) - labels.begin()));
  for (SampleRecord& s : r.samples) {
    for (std::size_t k = 0; k < s.statuses.size() && !s.failed; ++k)
      if (s.statuses[k] != SimStatus::completed) {
        s.failed = true;
        s.failure = problem.scenario().cases[problem.cases()[k]].name + ": " + std::string(to_string(s.statuses[k]));
      }
    if (s.failed) continue;
    ++r.completed;
    for (std::size_t j = 0; j < limits.size(); ++j) {
      const std::size_t at = limit_column[j];
      if (!(s.metrics[at] <= limits[j].max)) {
        s.failed = true;
        s.failure = labels[at] + " = " + sig(s.metrics[at], 4) + " > " + sig(limits[j].max, 4);
        break;
      }
    }
  }
  for (const SampleRecord& s : r.samples) r.failures += s.failed ? 1 : 0;
  r.failure_interval = clopper_pearson(r.failures, o.samples);
  for (std::size_t i = 0; i < m; ++i) {
    std::vector<double> v;
    for (const SampleRecord& s : r.samples)
      if (s.finished()) v.push_back(s.metrics[i]);
    r.statistics.push_back(summarise(std::move(v)));
  }
  // The worst sample: the first that failed, else the largest first metric.
  const auto failed = std::find_if(r.samples.begin(), r.samples.end(), [](const SampleRecord& s) { return s.failed; });
  if (failed != r.samples.end()) {
    r.worst = static_cast<std::size_t>(failed - r.samples.begin());
    r.worst_reason = "the first failed sample (" + failed->failure + ")";
  } else {
    for (std::size_t j = 1; j < n; ++j)
      if (r.samples[j].metrics[0] > r.samples[r.worst].metrics[0]) r.worst = j;
    r.worst_reason = "no sample failed: the largest " + labels[0];
  }

  {
    // One batch: the nominal controller (the "nominal" column, always), then
    // for the sensitivity each gain scaled down and up, on the unperturbed
    // cases with the verification seed.
    std::vector<std::string> gains;
    if (o.sensitivity) {
      r.step = problem.uncertainty().sensitivity_step;
      gains = sensitivity_gains(problem.scenario(), problem.controller());
    }
    std::vector<ControllerSpec> controllers{problem.controller()};
    for (const std::string& g : gains)
      for (double f : {1.0 - r.step, 1.0 + r.step}) {
        ControllerSpec c = problem.controller();
        nlohmann::json& v = c.params[g];
        if (v.is_number()) v = v.get<double>() * f;
        else
          for (auto& e : v) e = e.get<double>() * f;
        controllers.push_back(std::move(c));
      }
    const ScenarioSpec base = problem.verified_scenario();
    const PreparedScenario prepared = prepare_scenario(base, "");
    std::vector<SimulationJob> jobs;
    for (const ControllerSpec& c : controllers)
      for (std::size_t k = 0; k < prepared.cases.size(); ++k)
        jobs.push_back({&prepared, k, c, case_seed(o.seed, k), {}, {}, 0.0});
    const auto outcomes = run_simulations(jobs, o.threads);
    const auto& metric_specs = problem.metrics();
    auto metrics_of = [&](std::size_t ci, bool& ok) {
      std::vector<std::vector<double>> rows;
      ok = true;
      for (std::size_t k = 0; k < prepared.cases.size(); ++k) {
        const SimSummary& s = outcomes[ci * prepared.cases.size() + k].summary;
        ok = ok && s.ok();
        std::vector<double>& row = rows.emplace_back();
        for (std::size_t i = 0; i < m; ++i) row.push_back(objective_value(metric_specs[i], s.metrics));
      }
      return aggregate_rows(metric_specs, rows);
    };
    bool ok0 = true;
    r.nominal_metrics = metrics_of(0, ok0);
    for (std::size_t gi = 0; gi < gains.size(); ++gi) {
      bool ok_minus = true, ok_plus = true;
      const auto minus = metrics_of(1 + 2 * gi, ok_minus), plus = metrics_of(2 + 2 * gi, ok_plus);
      GainSensitivity s{gains[gi], {}, 0.0};
      for (std::size_t i = 0; i < m; ++i) {
        const double j0 = r.nominal_metrics[i];
        const double e = ok0 && ok_minus && ok_plus && j0 != 0.0 && std::isfinite(j0)
                             ? (plus[i] - minus[i]) / (2.0 * r.step * j0)
                             : NAN;
        s.elasticity.push_back(e);
        if (std::isfinite(e)) s.rank_key = std::max(s.rank_key, std::abs(e));
      }
      r.sensitivity.push_back(std::move(s));
    }
    std::stable_sort(r.sensitivity.begin(), r.sensitivity.end(),
                     [](const GainSensitivity& a, const GainSensitivity& b) { return a.rank_key > b.rank_key; });
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace sptune
