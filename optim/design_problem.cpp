#include "optim/design_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lib/config/input_error.hpp"
#include "lib/control/controller_registry.hpp"
#include "optim/objective_aggregate.hpp"
#include "optim/objective_catalogue.hpp"

namespace sptune {
namespace {

// A worker's simulator and its copy of the typed parameters, whose searched
// fields each candidate overwrites.
struct DesignWorkspace final : ga::ProblemWorkspace {
  ClosedLoopSimulator sim;
  std::unique_ptr<ControllerParameters> params;
  // The candidate whose parts this worker simulates, and its controller.
  std::vector<double> x;
  std::unique_ptr<Controller> controller;
};

}  // namespace

double CandidateResult::violation() const {
  double v = 0.0;
  for (double g : constraints) v += std::max(0.0, g);
  return v;
}

std::size_t CandidateResult::failures() const {
  return static_cast<std::size_t>(std::count(sample_failed.begin(), sample_failed.end(), true));
}

DesignProblem::DesignProblem(const DesignSpec& spec, const PreparedScenario& scenario, std::vector<std::size_t> cases,
                             std::uint64_t seed, std::string name, std::optional<DesignSamples> samples,
                             std::string source)
    : spec_(spec),
      scenario_(scenario),
      cases_(std::move(cases)),
      seed_(seed),
      name_(std::move(name)),
      layout_(spec, source),
      samples_(std::move(samples)) {
  if (spec_.uncertainty.has_value() != samples_.has_value())
    throw std::invalid_argument("DesignProblem: design.uncertainty and the drawn samples go together");
  // Fail on bad parameter names or values before any simulation: build the
  // controller at both corners of the search box.
  // The layout has read the parameters at the lower corner already.
  (void)layout_.typed_parameters()->make_controller(scenario_.nominal);
  (void)make_controller({spec_.controller, layout_.parameters(layout_.upper_corner())}, scenario_.nominal,
                        JsonPath{source, "/design"});
  // min_gain acts on a parameter the design gives or searches (not on a default).
  const nlohmann::json given = layout_.parameters(layout_.lower_corner());
  for (const ConstraintSpec& c : spec_.constraints)
    if (c.type == "min_gain" && !given.contains(*c.param))
      throw InputError(JsonPath{source, "/design/constraints"}.where(), "min_gain: no parameter \"" + *c.param + "\"");
  constraint_cases_ = constraint_cases(source);
  has_min_gain_ = std::any_of(spec_.constraints.begin(), spec_.constraints.end(),
                              [](const ConstraintSpec& c) { return c.type == "min_gain"; });
  rate_limited_ = samples_ && std::any_of(spec_.constraints.begin(), spec_.constraints.end(),
                                          [](const ConstraintSpec& c) { return c.type == "max_failure_rate"; });
}

std::vector<std::vector<bool>> DesignProblem::constraint_cases(const std::string& source) const {
  std::vector<std::vector<bool>> acts_on;
  for (std::size_t i = 0; i < spec_.constraints.size(); ++i) {
    const ConstraintSpec& c = spec_.constraints[i];
    const JsonPath at = JsonPath{source, "/design/constraints"}.key(std::to_string(i));
    std::vector<bool> on(cases_.size(), !c.step_limit() || c.cases.empty());
    for (const std::string& n : c.cases) {
      const auto it = std::find_if(cases_.begin(), cases_.end(), [&](std::size_t k) { return scenario_.cases[k].name == n; });
      if (it == cases_.end()) throw InputError(at.key("cases").where(), "\"" + n + "\" is not a design case");
      on[static_cast<std::size_t>(it - cases_.begin())] = true;
    }
    if (c.step_limit())
      for (std::size_t k = 0; k < cases_.size(); ++k)
        if (on[k] && !scenario_.cases[cases_[k]].options.metrics.step)
          throw InputError(at.key(c.cases.empty() ? "type" : "cases").where(),
                           c.type + " acts on case \"" + scenario_.cases[cases_[k]].name +
                               "\", which has no step analysis (its trajectory is not a step); name the step cases "
                               "in \"cases\"");
    acts_on.push_back(std::move(on));
  }
  return acts_on;
}

std::unique_ptr<ga::ProblemWorkspace> DesignProblem::make_workspace() const {
  auto ws = std::make_unique<DesignWorkspace>();
  ws->params = layout_.typed_parameters();
  return ws;
}

std::uint64_t DesignProblem::case_seed_of(std::size_t k) const { return case_seed(seed_, cases_[k]); }

std::size_t DesignProblem::simulation_count() const { return samples_ ? samples_->cases.size() : cases_.size(); }

const PreparedCase& DesignProblem::simulated_case(std::size_t i) const {
  return samples_ ? samples_->cases[i] : scenario_.cases[cases_[i]];
}

CandidateResult DesignProblem::evaluate_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                                  std::vector<TraceRecorder>* traces) const {
  CandidateResult r = score_candidate(x, sim, traces);
  r.params = layout_.parameters(x);
  return r;
}

std::unique_ptr<ControllerParameters> DesignProblem::typed_at(std::span<const double> x) const {
  auto params = layout_.typed_parameters();
  layout_.apply(x, *params);
  return params;
}

CandidateResult DesignProblem::score_candidate(std::span<const double> x, ClosedLoopSimulator& sim,
                                               std::vector<TraceRecorder>* traces) const {
  return simulate(*typed_at(x), sim, traces);
}

CandidateResult DesignProblem::evaluate_params(const nlohmann::json& params, ClosedLoopSimulator& sim,
                                               std::vector<TraceRecorder>* traces) const {
  CandidateResult r =
      simulate(*load_controller_parameters({spec_.controller, params}, JsonPath{"", "/design"}), sim, traces);
  r.params = params;
  return r;
}

CandidateResult DesignProblem::evaluate_cases(std::span<const double> x, ClosedLoopSimulator& sim,
                                              std::vector<TraceRecorder>& traces) const {
  CandidateResult r = simulate(*typed_at(x), sim, &traces, true);
  r.params = layout_.parameters(x);
  return r;
}

std::vector<std::pair<std::vector<double>, SimStatus>> DesignProblem::objectives_per_case(
    const CandidateResult& r) const {
  const std::size_t nc = cases_.size(), n = r.per_case.size() / nc;
  std::vector<std::pair<std::vector<double>, SimStatus>> out;
  for (std::size_t k = 0; k < nc; ++k) {
    std::vector<std::vector<double>> rows;
    SimStatus status = SimStatus::completed;
    for (std::size_t j = 0; j < n; ++j) {
      rows.push_back(r.per_case[j * nc + k]);
      const SimStatus st = r.summaries[j * nc + k].status;
      if (status == SimStatus::completed) status = st;
    }
    out.emplace_back(n == 1 ? rows.front() : aggregate_rows(spec_.objectives, rows), status);
  }
  return out;
}

std::size_t DesignProblem::limit_count() const { return samples_ ? samples_->uncertainty.limits.size() : 0; }

std::size_t DesignProblem::part_size() const {
  return kRecordFixedFields + spec_.constraints.size() + limit_count() + spec_.objectives.size();
}

// A simulation's record, in the order aggregate() reads it: [0] finished,
// [1] its share of the divergence constraint, [2..4] peak and RMS force and
// chattering, then one value per step-limit constraint acting on its case,
// one per failure limit (sampled runs), one per objective.
void DesignProblem::record(std::size_t k, const SimSummary& s, const PreparedCase& c, bool sampled,
                           std::span<double> out) const {
  out[0] = s.ok() ? 1.0 : 0.0;
  out[1] = s.ok() ? 0.0 : 1e-3 + (1.0 - s.stop_time / c.options.horizon);
  out[2] = s.metrics.effort.peak_force;
  out[3] = s.metrics.effort.rms_force;
  out[4] = s.metrics.effort.chattering;
  double* step = out.data() + kRecordFixedFields;
  for (std::size_t i = 0; i < spec_.constraints.size(); ++i) {
    const ConstraintSpec& cs = spec_.constraints[i];
    step[i] = 0.0;
    if (!cs.step_limit() || !constraint_cases_[i][k]) continue;
    double v = std::numeric_limits<double>::infinity();
    if (s.metrics.step) {
      const StepMetrics& st = *s.metrics.step;
      v = cs.type == "max_overshoot"   ? st.overshoot_percent
          : cs.type == "max_rise_time" ? st.rise_time.value_or(v)
                                       : st.settling_time.value_or(v);
    }
    step[i] = std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  }
  double* limit = step + spec_.constraints.size();
  for (std::size_t i = 0; i < limit_count(); ++i)
    limit[i] = sampled ? objective_value(samples_->uncertainty.limits[i].objective(), s.metrics) : 0.0;
  double* objective = limit + limit_count();
  for (std::size_t i = 0; i < spec_.objectives.size(); ++i) objective[i] = objective_value(spec_.objectives[i], s.metrics);
}

DesignProblem::Aggregate DesignProblem::aggregate(const ControllerParameters* params, std::span<const double> records,
                                                  bool sampled) const {
  Aggregate a;
  const std::size_t m = spec_.objectives.size(), nc = cases_.size(), width = part_size();
  const std::size_t n = records.size() / (width * nc), nl = sampled ? limit_count() : 0;
  const std::size_t steps = kRecordFixedFields, limits_at = steps + spec_.constraints.size(),
                    objectives_at = limits_at + limit_count();
  std::vector<double> limit_worst(nl, 0.0);
  double unfinished = 0.0, peak = 0.0, rms_force = 0.0, chattering = 0.0;
  std::vector<double> step_worst(spec_.constraints.size(), 0.0);
  std::vector<std::vector<double>> rows, finished_rows;
  for (std::size_t j = 0; j < n; ++j) {
    bool finished = true;
    std::fill(limit_worst.begin(), limit_worst.end(), 0.0);
    for (std::size_t k = 0; k < nc; ++k) {
      const double* rec = records.data() + (j * nc + k) * width;
      if (rec[0] == 0.0) {
        unfinished += rec[1];
        finished = false;
      }
      peak = std::max(peak, rec[2]);
      rms_force = std::max(rms_force, rec[3]);
      chattering = std::max(chattering, rec[4]);
      for (std::size_t i = 0; i < spec_.constraints.size(); ++i)
        if (spec_.constraints[i].step_limit() && constraint_cases_[i][k])
          step_worst[i] = std::max(step_worst[i], rec[steps + i]);
      for (std::size_t i = 0; i < nl; ++i) limit_worst[i] = std::max(limit_worst[i], rec[limits_at + i]);
      rows.emplace_back(rec + objectives_at, rec + objectives_at + m);
    }
    if (sampled) {
      bool failed = !finished;
      for (std::size_t i = 0; i < nl; ++i) failed = failed || !(limit_worst[i] <= samples_->uncertainty.limits[i].max);
      a.sample_failed.push_back(failed);
    }
    if (finished)
      for (std::size_t k = 0; k < nc; ++k) finished_rows.push_back(rows[j * nc + k]);
  }
  // Objectives over the samples that finished (a diverged run's metrics stop
  // where it did); over everything when none did, which is infeasible anyway.
  a.objectives = aggregate_rows(spec_.objectives, finished_rows.empty() || !sampled ? rows : finished_rows);
  // With a failure-rate limit, a sample that did not finish is one of the failures it counts.
  a.constraints.push_back(sampled && rate_limited_ ? 0.0 : unfinished);
  const auto failures = static_cast<double>(std::count(a.sample_failed.begin(), a.sample_failed.end(), true));
  for (std::size_t ci = 0; ci < spec_.constraints.size(); ++ci) {
    const ConstraintSpec& c = spec_.constraints[ci];
    if (c.type == "min_gain") {
      // On the parameter as simulated (one value or six).
      const auto numbers = params->numbers(*c.param);
      if (!numbers)
        throw InputError(JsonPath{"", "/design/constraints"}.where(),
                         "min_gain: no number parameter \"" + *c.param + "\"");
      const std::vector<double>& v = *numbers;
      double g = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < std::max(v.size(), c.bound->size()); ++i) {
        const double value = v[std::min(i, v.size() - 1)];
        const double bound = (*c.bound)[std::min(i, c.bound->size() - 1)];
        g = std::max(g, (bound - value) / bound);
      }
      a.constraints.push_back(g);
    } else if (c.type == "max_failure_rate") {
      // As simulated without samples (evaluate_cases): not judged.
      const double rate = sampled ? failures / static_cast<double>(n) : 0.0;
      a.constraints.push_back(rate - *c.limit);
    } else {
      const double worst = c.type == "max_peak_force"   ? peak
                           : c.type == "max_rms_force"  ? rms_force
                           : c.type == "max_chattering" ? chattering
                                                        : step_worst[ci];
      // Relative excess, at most 10: a step that never settles is very infeasible, not infinitely.
      const double g = (worst - *c.limit) / *c.limit;
      a.constraints.push_back(std::isnan(g) ? 10.0 : std::min(g, 10.0));
    }
  }
  a.rows = std::move(rows);
  return a;
}

CandidateResult DesignProblem::simulate(const ControllerParameters& params, ClosedLoopSimulator& sim,
                                        std::vector<TraceRecorder>* traces, bool as_given) const {
  CandidateResult r;
  const std::size_t nc = cases_.size(), width = part_size();
  const bool sampled = samples_ && !as_given;
  const std::size_t n = sampled ? samples_->count() : 1;
  std::vector<double> records(n * nc * width);
  // One controller for all simulations: the loop resets it at each one's first sample.
  const auto controller = params.make_controller(scenario_.nominal);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t k = 0; k < nc; ++k) {
      const PreparedCase& c = sampled ? simulated_case(j * nc + k) : scenario_.cases[cases_[k]];
      TraceRecorder* trace = traces && !sampled ? &(*traces)[k] : nullptr;
      SimSummary s = sim.run(c.setup(scenario_.nominal), *controller, case_seed_of(k), trace);
      record(k, s, c, sampled, std::span<double>(records).subspan((j * nc + k) * width, width));
      r.summaries.push_back(std::move(s));
    }
  Aggregate a = aggregate(&params, records, sampled);
  r.objectives = std::move(a.objectives);
  r.constraints = std::move(a.constraints);
  r.sample_failed = std::move(a.sample_failed);
  r.per_case = std::move(a.rows);
  return r;
}

void DesignProblem::do_evaluate_part(std::span<const double> x, const ga::EvaluationContext& context,
                                     std::size_t part, std::span<double> values) const {
  auto* ws = static_cast<DesignWorkspace*>(context.workspace);
  std::unique_ptr<DesignWorkspace> local;
  if (!ws) {
    local.reset(static_cast<DesignWorkspace*>(make_workspace().release()));
    ws = local.get();
  }
  // A worker's parts of one candidate share its controller (reset at each run's first sample).
  if (!ws->controller || !std::equal(x.begin(), x.end(), ws->x.begin(), ws->x.end())) {
    layout_.apply(x, *ws->params);
    ws->controller = ws->params->make_controller(scenario_.nominal);
    ws->x.assign(x.begin(), x.end());
  }
  const std::size_t k = part % cases_.size();
  const PreparedCase& c = simulated_case(part);
  const SimSummary s = ws->sim.run(c.setup(scenario_.nominal), *ws->controller, case_seed_of(k));
  record(k, s, c, samples_.has_value(), values);
}

void DesignProblem::do_combine_parts(std::span<const double> x, std::span<const double> values,
                                     std::span<double> objectives, std::span<double> constraints) const {
  const auto params = has_min_gain_ ? typed_at(x) : nullptr;
  const Aggregate a = aggregate(params.get(), values, samples_.has_value());
  std::copy(a.objectives.begin(), a.objectives.end(), objectives.begin());
  std::copy(a.constraints.begin(), a.constraints.end(), constraints.begin());
}

void DesignProblem::do_evaluate(std::span<const double> x, const ga::EvaluationContext& context,
                                std::span<double> objectives, std::span<double> constraints) const {
  auto* ws = static_cast<DesignWorkspace*>(context.workspace);
  std::unique_ptr<DesignWorkspace> local;
  if (!ws) {
    local.reset(static_cast<DesignWorkspace*>(make_workspace().release()));
    ws = local.get();
  }
  layout_.apply(x, *ws->params);
  const CandidateResult r = simulate(*ws->params, ws->sim);
  std::copy(r.objectives.begin(), r.objectives.end(), objectives.begin());
  std::copy(r.constraints.begin(), r.constraints.end(), constraints.begin());
}

std::vector<std::string> DesignProblem::objective_labels() const {
  std::vector<std::string> out;
  for (const auto& o : spec_.objectives) out.push_back(objective_label(o));
  return out;
}

std::vector<std::string> DesignProblem::constraint_labels() const {
  std::vector<std::string> out = {"no_divergence"};
  for (const auto& c : spec_.constraints) out.push_back(c.type == "min_gain" ? "min_gain " + *c.param : c.type);
  return out;
}

}  // namespace sptune
