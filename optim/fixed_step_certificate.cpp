#include "optim/fixed_step_certificate.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>

#include "lib/config/input_error.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/sim/rk4_integrator.hpp"

namespace sptune {

namespace {

using Values = std::optional<std::vector<double>>;

// Every simulation of one batch (candidates x parts) in parallel; the results
// are stored by index, so they do not depend on the thread count.
struct Batch {
  const CertificateRequest& request;
  const PartEvaluation& evaluate;
  const PartCombination& combine;

  std::vector<Values> run(const std::vector<std::size_t>& candidates, const IntegratorSpec& integrator) const {
    const std::size_t parts = request.parts;
    std::vector<std::optional<std::vector<double>>> part_values(candidates.size() * parts);
    std::exception_ptr error;
    const int n = static_cast<int>(part_values.size());
#pragma omp parallel num_threads(request.threads > 0 ? request.threads : omp_get_max_threads())
    {
      ClosedLoopSimulator sim;
      sim.override_integrator(integrator);
#pragma omp for schedule(dynamic, 1)
      for (int j = 0; j < n; ++j) {
        const std::size_t u = static_cast<std::size_t>(j);
        try {
          part_values[u] = evaluate(candidates[u / parts], u % parts, sim);
        } catch (...) {
#pragma omp critical(sptune_certificate_error)
          if (!error) error = std::current_exception();
        }
      }
    }
    if (error) std::rethrow_exception(error);
    std::vector<Values> out(candidates.size());
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      std::vector<std::vector<double>> values;
      for (std::size_t p = 0; p < parts; ++p) {
        if (!part_values[c * parts + p]) break;
        values.push_back(*part_values[c * parts + p]);
      }
      if (values.size() == parts) out[c] = combine(candidates[c], values);
    }
    return out;
  }
};

double relative_deviation(double value, double reference) {
  if (value == reference) return 0.0;
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0) return std::numeric_limits<double>::infinity();
  return std::abs(value - reference) / std::abs(reference);
}

std::vector<double> deviations(const Values& value, const Values& reference, std::size_t n) {
  if (!value && !reference) return std::vector<double>(n, 0.0);  // neither finished: they agree
  if (!value || !reference) return std::vector<double>(n, std::numeric_limits<double>::infinity());
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = relative_deviation((*value)[i], (*reference)[i]);
  return d;
}

// The largest deviation over the quantities that count.
double worst_of(const std::vector<Values>& values, const std::vector<Values>& reference,
                const std::vector<CertifiedCandidate>& candidates, std::size_t n) {
  double worst = 0.0;
  for (std::size_t j = 0; j < values.size(); ++j) {
    const std::vector<double> d = deviations(values[j], reference[j], n);
    for (std::size_t q = 0; q < n; ++q)
      if (!candidates[j].ill_conditioned[q]) worst = std::max(worst, d[q]);
  }
  return worst;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string percent_text(double d) {
  if (!std::isfinite(d)) return "a run that finished under one integrator only";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %%", 100.0 * d);
  return buf;
}

}  // namespace

IntegratorSpec certificate_reference() {
  IntegratorSpec r;
  // Ten times tighter than the fast defaults in every absolute tolerance and
  // a hundred in the relative one: about 1e-4 of the metrics, measured.
  r.method = IntegratorMethod::cvode_adams;
  r.rtol = 1e-6;
  r.atol_position = r.atol_angle = 1e-12;
  r.atol_velocity = r.atol_angular_velocity = 1e-8;
  r.first_step = "learnt";
  return r;
}

// As accurate as the first, on another sequence of steps (CVODE's own first
// step in every interval): a quantity the two disagree on is decided by the
// perturbation, not by the accuracy.
IntegratorSpec certificate_second_reference() {
  IntegratorSpec r = certificate_reference();
  r.first_step = "estimate";
  return r;
}

double rk4_step(double rk4_max_step, double ts) { return ts / rk4_steps(ts, rk4_max_step); }

double smallest_sample_period(const PreparedScenario& prepared, const std::vector<std::size_t>& cases) {
  double ts = prepared.cases[cases.front()].options.sample_period;
  for (std::size_t k : cases) ts = std::min(ts, prepared.cases[k].options.sample_period);
  return ts;
}

nlohmann::json skipped_certificate_json(IntegratorMethod method) {
  return {{"skipped", "integrated with " + std::string(enum_name(method)) + " (error-controlled), not a fixed step"}};
}

FixedStepCertificate certify_fixed_step(const CertificateRequest& request, const PartEvaluation& evaluate,
                                        const PartCombination& combine) {
  if (request.checked.method != IntegratorMethod::rk4 && request.checked.method != IntegratorMethod::arkode_erk)
    throw InputError("fixed-step certificate", "checks the rk4 or arkode_erk integrator, not \"" +
                                                   std::string(enum_name(request.checked.method)) + "\"");
  if (request.roles.size() != request.fixed_step.size())
    throw InputError("fixed-step certificate", "one role and one (possibly absent) value set per candidate");
  if (request.parts < 1) throw InputError("fixed-step certificate", "needs at least one simulation per candidate");
  const auto t0 = std::chrono::steady_clock::now();
  const Batch batch{request, evaluate, combine};
  const std::size_t nq = request.quantity_names.size();
  FixedStepCertificate c;
  c.checked = request.checked;
  c.reference = certificate_reference();
  c.threshold = request.checked.certificate_threshold;
  c.reference.certificate_threshold = c.threshold;
  c.step = rk4_step(request.checked.rk4_max_step, request.sample_period);
  c.quantity_names = request.quantity_names;

  std::vector<std::size_t> all(request.roles.size()), missing;
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = i;
    if (!request.fixed_step[i]) missing.push_back(i);
  }
  const std::vector<Values> reference = batch.run(all, c.reference);
  std::vector<Values> fixed(request.fixed_step.begin(), request.fixed_step.end());
  if (!missing.empty()) {
    const std::vector<Values> computed = batch.run(missing, request.checked);
    for (std::size_t j = 0; j < missing.size(); ++j) fixed[missing[j]] = computed[j];
  }

  std::vector<std::size_t> failing;
  for (std::size_t i = 0; i < all.size(); ++i) {
    CertifiedCandidate cc{request.roles[i], fixed[i], reference[i], deviations(fixed[i], reference[i], nq), {},
                          std::vector<bool>(nq, false)};
    if (*std::max_element(cc.deviation.begin(), cc.deviation.end()) > c.threshold) failing.push_back(i);
    c.candidates.push_back(std::move(cc));
  }
  // Is the reference itself decided where the fixed step disagrees with it?
  if (!failing.empty()) {
    const std::vector<Values> second = batch.run(failing, certificate_second_reference());
    for (std::size_t j = 0; j < failing.size(); ++j) {
      CertifiedCandidate& cc = c.candidates[failing[j]];
      cc.reference_spread = deviations(second[j], cc.reference, nq);
      for (std::size_t q = 0; q < nq; ++q) {
        cc.ill_conditioned[q] = cc.reference_spread[q] > 0.1 * c.threshold;
        c.ill_conditioned += cc.ill_conditioned[q] ? 1 : 0;
      }
    }
  }
  c.worst_deviation.assign(nq, 0.0);
  for (const CertifiedCandidate& cc : c.candidates)
    for (std::size_t q = 0; q < nq; ++q)
      if (!cc.ill_conditioned[q]) c.worst_deviation[q] = std::max(c.worst_deviation[q], cc.deviation[q]);
  for (double d : c.worst_deviation) c.worst = std::max(c.worst, d);
  c.passed = c.worst <= c.threshold;

  // Failed: halve the RK4 step until the candidates agree with the reference
  // (an error-controlled integrator has no step to halve).
  const int halvings = request.checked.method == IntegratorMethod::rk4 ? request.max_halvings : 0;
  for (int h = 1; !c.passed && h <= halvings; ++h) {
    IntegratorSpec finer = request.checked;
    finer.rk4_max_step = c.step / std::pow(2.0, h);
    StepTrial trial{finer.rk4_max_step, rk4_step(finer.rk4_max_step, request.sample_period), 0.0, false};
    trial.worst_deviation = worst_of(batch.run(all, finer), reference, c.candidates, nq);
    trial.passes = trial.worst_deviation <= c.threshold;
    c.finer.push_back(trial);
    if (trial.passes) {
      c.passing_rk4_max_step = trial.rk4_max_step;
      break;
    }
  }
  c.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

nlohmann::json certificate_json(const FixedStepCertificate& c) {
  auto finite_or_null = [](double d) { return std::isfinite(d) ? nlohmann::json(d) : nlohmann::json(nullptr); };
  auto values = [](const Values& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json candidates = nlohmann::json::array();
  for (const CertifiedCandidate& cc : c.candidates) {
    nlohmann::json d = nlohmann::json::array(), spread = nlohmann::json::array();
    for (double x : cc.deviation) d.push_back(finite_or_null(x));
    for (double x : cc.reference_spread) spread.push_back(finite_or_null(x));
    nlohmann::json entry = {{"role", cc.role},
                            {"fixed_step", values(cc.fixed_step)},
                            {"reference", values(cc.reference)},
                            {"relative_deviation", d}};
    if (!cc.reference_spread.empty()) {
      entry["reference_spread"] = spread;
      entry["ill_conditioned"] = cc.ill_conditioned;
    }
    candidates.push_back(entry);
  }
  nlohmann::json worst = nlohmann::json::object();
  for (std::size_t q = 0; q < c.quantity_names.size(); ++q) worst[c.quantity_names[q]] = finite_or_null(c.worst_deviation[q]);
  nlohmann::json finer = nlohmann::json::array();
  for (const StepTrial& t : c.finer)
    finer.push_back({{"rk4_max_step", t.rk4_max_step},
                     {"step", t.step},
                     {"worst_relative_deviation", finite_or_null(t.worst_deviation)},
                     {"passes", t.passes}});
  nlohmann::json j = {{"passed", c.passed},
                      {"threshold", c.threshold},
                      {"checked", save_value(c.checked)},
                      {"step", c.step},
                      {"reference", save_value(c.reference)},
                      {"second_reference", save_value(certificate_second_reference())},
                      {"ill_conditioned_quantities", c.ill_conditioned},
                      {"quantities", c.quantity_names},
                      {"worst_relative_deviation", worst},
                      {"worst", finite_or_null(c.worst)},
                      {"candidates", candidates},
                      {"finer_steps_tried", finer},
                      {"wall_seconds", c.wall_seconds}};
  j["passing_rk4_max_step"] = c.passing_rk4_max_step ? nlohmann::json(*c.passing_rk4_max_step) : nlohmann::json(nullptr);
  return j;
}

std::string certificate_summary(const FixedStepCertificate& c) {
  std::size_t wq = 0;
  for (std::size_t q = 0; q < c.worst_deviation.size(); ++q)
    if (!(c.worst_deviation[q] <= c.worst_deviation[wq])) wq = q;
  const std::string where = c.quantity_names.empty() ? "" : " (" + c.quantity_names[wq] + ")";
  const std::string checked =
      c.checked.method == IntegratorMethod::rk4
          ? "RK4 at a " + seconds_text(c.step) + " step"
          : std::string(enum_name(c.checked.method)) + " (" + c.checked.erk_table + ", rtol " + number_text(c.checked.rtol) + ")";
  std::string s = "fixed-step certificate: " + checked + " against CVODE (rtol " +
                  number_text(c.reference.rtol) + ") on " + std::to_string(c.candidates.size()) + " candidate(s): largest deviation " +
                  percent_text(c.worst) + where + (c.passed ? ", passed" : ", FAILED") + " (threshold " +
                  percent_text(c.threshold) + ")";
  if (c.ill_conditioned > 0)
    s += "\n  " + std::to_string(c.ill_conditioned) +
         " quantity value(s) left out: two tight CVODE runs disagree on them by more than a tenth of the threshold "
         "(a chattering loop; no integrator decides them)";
  if (c.passed) return s;
  if (c.checked.method != IntegratorMethod::rk4)
    s += "\n  use \"method\": \"cvode_adams\", or a smaller rtol";
  else if (c.passing_rk4_max_step)
    s += "\n  simulation.integrator.rk4_max_step = " + seconds_text(*c.passing_rk4_max_step) + " passes (" +
         percent_text(c.finer.back().worst_deviation) + "); or a smaller sample_period, or method cvode_adams";
  else
    s += "\n  no RK4 step down to " + seconds_text(c.finer.empty() ? c.step : c.finer.back().step) +
         " passes: use \"method\": \"cvode_adams\" (or \"auto\")";
  return s;
}

}  // namespace sptune
