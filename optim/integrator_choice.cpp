#include "optim/integrator_choice.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "lib/config/input_error.hpp"
#include "lib/config/json_saver.hpp"

namespace sptune {

std::vector<std::string> tracking_quantity_names() {
  return {"rms_error[x,y,z]", "rms_error[alpha,beta,gamma]", "max_abs_error[x,y,z]", "max_abs_error[alpha,beta,gamma]",
          "rms_force",        "peak_force",                  "chattering"};
}

std::vector<double> tracking_quantities(const SimMetrics& m) {
  double rms_t = 0, rms_r = 0, max_t = 0, max_r = 0;
  for (int i = 0; i < 3; ++i) {
    rms_t += m.rms_error[i] * m.rms_error[i];
    rms_r += m.rms_error[i + 3] * m.rms_error[i + 3];
    max_t = std::max(max_t, m.max_abs_error[i]);
    max_r = std::max(max_r, m.max_abs_error[i + 3]);
  }
  return {std::sqrt(rms_t), std::sqrt(rms_r), max_t, max_r, m.effort.rms_force, m.effort.peak_force, m.effort.chattering};
}

FixedStepCertificate certify_simulations(const PreparedScenario& prepared, const ControllerSpec& controller,
                                         const SimulationCertificateOptions& options) {
  const std::vector<std::size_t> cases = options.cases.empty() ? all_cases(prepared) : options.cases;
  for (std::size_t k : cases)
    if (k >= prepared.cases.size())
      throw InputError("certificate options: cases", "case " + std::to_string(k) + " of a scenario with " +
                                                         std::to_string(prepared.cases.size()));
  const std::vector<SimMetrics>* fixed_step = options.fixed_step;
  if (fixed_step && fixed_step->size() != cases.size())
    throw InputError("certificate options: fixed_step", "needs one metrics set per case (" +
                                                            std::to_string(cases.size()) + ")");
  const std::uint64_t seed = options.seed;
  CertificateRequest request;
  for (std::size_t k : cases)
    for (const std::string& n : tracking_quantity_names()) request.quantity_names.push_back(prepared.cases[k].name + ": " + n);
  request.sample_period = smallest_sample_period(prepared, cases);
  request.roles = {"controller"};
  request.fixed_step = {std::nullopt};
  if (fixed_step) {
    std::vector<double> q;
    for (const SimMetrics& m : *fixed_step) {
      const std::vector<double> v = tracking_quantities(m);
      q.insert(q.end(), v.begin(), v.end());
    }
    request.fixed_step = {q};
  }
  request.checked = options.checked;
  request.parts = cases.size();
  request.threads = options.threads;
  const PartEvaluation evaluate = [&](std::size_t, std::size_t part,
                                      ClosedLoopSimulator& sim) -> std::optional<std::vector<double>> {
    const std::size_t k = cases[part];
    const PreparedCase& c = prepared.cases[k];
    auto ctrl = make_controller(controller, prepared.nominal, JsonPath{"", "/controller"});
    const SimSummary r = sim.run(c.setup(prepared.nominal), *ctrl, case_seed(seed, k));
    if (!r.ok()) return std::nullopt;
    return tracking_quantities(r.metrics);
  };
  const PartCombination concatenate = [](std::size_t, const std::vector<std::vector<double>>& parts) {
    std::vector<double> q;
    for (const auto& p : parts) q.insert(q.end(), p.begin(), p.end());
    return q;
  };
  return certify_fixed_step(request, evaluate, concatenate);
}

IntegratorChoice choose_integrator(const IntegratorSpec& requested,
                                   const std::function<FixedStepCertificate(const IntegratorSpec&)>& certify) {
  IntegratorSpec rk4 = requested;
  rk4.method = IntegratorMethod::rk4;
  IntegratorChoice choice;
  choice.certificate = certify(rk4);
  choice.chosen = rk4;
  if (choice.certificate.passed) {
    // RK4 as asked.
  } else if (choice.certificate.passing_rk4_max_step) {
    choice.chosen.rk4_max_step = *choice.certificate.passing_rk4_max_step;
  } else {
    // The one-step adaptive path costs about half what CVODE does on this
    // loop (docs/simulation.md); CVODE when it does not pass either.
    IntegratorSpec erk = rk4;
    erk.method = IntegratorMethod::arkode_erk;
    erk.erk_table = "bogacki_shampine";
    choice.adaptive_certificate = certify(erk);
    choice.chosen = erk;
    if (!choice.adaptive_certificate->passed) choice.chosen.method = IntegratorMethod::cvode_adams;
  }
  return choice;
}

std::optional<IntegratorChoice> resolve_auto_integrator(PreparedScenario& prepared, const std::vector<std::size_t>& cases,
                                                        const ControllerSpec& controller, std::uint64_t seed, int threads) {
  bool any = false;
  for (const PreparedCase& c : prepared.cases) any = any || c.options.integrator.method == IntegratorMethod::automatic;
  if (!any) return std::nullopt;
  const IntegratorChoice choice =
      choose_integrator(prepared.cases[cases.front()].options.integrator, [&](const IntegratorSpec& checked) {
        return certify_simulations(prepared, controller, {.cases = cases, .seed = seed, .checked = checked, .threads = threads});
      });
  for (PreparedCase& c : prepared.cases) c.options.integrator = choice.chosen;
  return choice;
}

std::optional<IntegratorChoice> resolve_auto_integrator(ScenarioSpec& spec, const std::string& source,
                                                        const ControllerSpec& controller, std::uint64_t seed, int threads) {
  if (spec.simulation.integrator.method != IntegratorMethod::automatic) return std::nullopt;
  PreparedScenario prepared = prepare_scenario(spec, source);
  auto choice = resolve_auto_integrator(prepared, all_cases(prepared), controller, seed, threads);
  if (choice) spec.simulation.integrator = choice->chosen;
  return choice;
}

std::vector<std::size_t> all_cases(const PreparedScenario& prepared) {
  std::vector<std::size_t> all(prepared.cases.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  return all;
}

nlohmann::json integrator_choice_json(const IntegratorChoice& choice) {
  nlohmann::json j = {{"chosen", save_value(choice.chosen)}, {"certificate", certificate_json(choice.certificate)}};
  if (choice.adaptive_certificate) j["adaptive_certificate"] = certificate_json(*choice.adaptive_certificate);
  return j;
}

std::string integrator_choice_summary(const IntegratorChoice& choice) {
  char buf[160];
  if (choice.chosen.method == IntegratorMethod::rk4)
    std::snprintf(buf, sizeof buf, "integrator auto: rk4 with rk4_max_step = %g s", choice.chosen.rk4_max_step);
  else
    std::snprintf(buf, sizeof buf, "integrator auto: %s (no RK4 step tried passed)",
                  std::string(enum_name(choice.chosen.method)).c_str());
  std::string s = std::string(buf) + "\n  " + certificate_summary(choice.certificate);
  if (choice.adaptive_certificate) s += "\n  " + certificate_summary(*choice.adaptive_certificate);
  return s;
}

}  // namespace sptune
