#include "optim/verify/verification_report.hpp"

#include <cmath>
#include <cstdio>

#include "lib/config/csv_field.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/number_text.hpp"
#include "optim/verify/uncertain_parameter.hpp"

namespace sptune {
namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string worst_status(const SampleRecord& s) { return std::string(to_string(s.status())); }

}  // namespace

nlohmann::json verification_json(const VerificationProblem& p, const VerificationResult& r, const VerifyContext& ctx) {
  const auto labels = p.metric_labels();
  const auto& names = p.parameter_names();
  nlohmann::json cases = nlohmann::json::array();
  for (std::size_t i : p.cases()) cases.push_back(p.scenario().cases[i].name);
  nlohmann::json params = nlohmann::json::array();
  for (const std::string& n : names) {
    const UncertainParameter* u = find_uncertain_parameter(n);
    params.push_back({{"name", n}, {"unit", u->unit}, {"distribution", save_value(p.uncertainty().parameters.at(n))}});
  }
  nlohmann::json stats = nlohmann::json::object(), nominal = nlohmann::json::object();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const SampleStatistics& s = r.statistics[i];
    stats[labels[i]] = {{"count", s.count},          {"mean", finite_or_null(s.mean)}, {"p50", finite_or_null(s.p50)},
                        {"p95", finite_or_null(s.p95)}, {"p99", finite_or_null(s.p99)},  {"max", finite_or_null(s.max)}};
    if (i < r.nominal_metrics.size()) nominal[labels[i]] = finite_or_null(r.nominal_metrics[i]);
  }
  const long n = static_cast<long>(r.samples.size());
  nlohmann::json by_reason = nlohmann::json::object();
  for (const SampleRecord& s : r.samples)
    if (s.failed) {
      const std::string key = worst_status(s) == "completed" ? "limit exceeded" : worst_status(s);
      by_reason[key] = by_reason.value(key, 0) + 1;
    }
  const SampleRecord& w = r.samples[r.worst];
  nlohmann::json wv = nlohmann::json::object(), wm = nlohmann::json::object();
  for (std::size_t j = 0; j < names.size(); ++j) wv[names[j]] = w.values[j];
  for (std::size_t i = 0; i < labels.size(); ++i) wm[labels[i]] = finite_or_null(w.metrics[i]);
  nlohmann::json ranked = nlohmann::json::array();
  for (const GainSensitivity& g : r.sensitivity) {
    nlohmann::json e = nlohmann::json::object();
    for (std::size_t i = 0; i < labels.size(); ++i) e[labels[i]] = finite_or_null(g.elasticity[i]);
    ranked.push_back({{"gain", g.gain}, {"max_abs_elasticity", g.rank_key}, {"elasticity", e}});
  }
  nlohmann::json limits = nlohmann::json::array();
  for (const LimitSpec& l : p.uncertainty().limits) limits.push_back(save_value(l));
  return {
      {"schema_version", kVerifySchemaVersion},
      {"sptune_version", ctx.version},
      {"scenario", ctx.scenario_name},
      {"scenario_source", ctx.scenario_source},
      {"controller", {{"type", p.controller().type}, {"params", p.controller().params}, {"source", ctx.controller_source}}},
      {"seed", ctx.seed},
      {"samples", n},
      {"cases", cases},
      {"parameters", params},
      {"metrics", labels},
      {"limits", limits},
      {"statistics", stats},
      {"nominal", nominal},
      {"completed_samples", r.completed},
      {"failure_probability",
       {{"failures", r.failures},
        {"samples", n},
        {"estimate", static_cast<double>(r.failures) / static_cast<double>(n)},
        {"interval", {r.failure_interval[0], r.failure_interval[1]}},
        {"confidence", 0.95},
        {"method", "Clopper-Pearson"},
        {"by_reason", by_reason}}},
      {"worst_sample",
       {{"index", r.worst},
        {"seed", w.seed},
        {"why", r.worst_reason},
        {"failed", w.failed},
        {"failure", w.failure},
        {"values", wv},
        {"metrics", wm},
        {"scenario", ctx.worst_scenario_file},
        {"rerun", "sptune simulate " + ctx.worst_scenario_file + " --seed " + std::to_string(w.seed)}}},
      {"sensitivity",
       {{"method", "one at a time: each gain scaled by 1 -/+ step on the unperturbed cases; elasticity = "
                   "(J(+) - J(-)) / (2 step J)"},
        {"step", r.step},
        {"ranked", ranked}}},
  };
}

std::string samples_csv(const VerificationProblem& p, const VerificationResult& r) {
  std::vector<std::string> header = {"sample", "seed"};
  for (const std::string& n : p.parameter_names()) header.push_back(n);
  for (const std::string& l : p.metric_labels()) header.push_back(l);
  header.insert(header.end(), {"status", "failed", "failure"});
  std::string out = csv_line(header);
  for (std::size_t j = 0; j < r.samples.size(); ++j) {
    const SampleRecord& s = r.samples[j];
    std::vector<std::string> row = {std::to_string(j), std::to_string(s.seed)};
    for (double v : s.values) row.push_back(exact_number(v));
    for (double v : s.metrics) row.push_back(std::isfinite(v) ? exact_number(v) : "");
    row.insert(row.end(), {worst_status(s), s.failed ? "1" : "0", s.failure});
    out += csv_line(row);
  }
  return out;
}

}  // namespace sptune
