#include "optim/design_certificate.hpp"

#include <algorithm>

#include "optim/front_choice.hpp"
#include "optim/objective_aggregate.hpp"
#include "optim/objective_catalogue.hpp"

namespace sptune {

namespace {

// One simulation per (candidate, simulation of a candidate), as the design
// runs them -- every case under every design sample when it has samples, so
// the values certified are the ones the GA ranked; the values are aggregated
// as the objectives are.
FixedStepCertificate certify_with(const DesignProblem& problem, CertificateRequest request,
                                  const std::vector<nlohmann::json>& params, int threads) {
  const auto& scenario_cases = problem.cases();
  const PreparedCase& first = problem.scenario().cases[scenario_cases.front()];
  request.quantity_names = problem.objective_labels();
  request.checked = first.options.integrator;
  request.sample_period = smallest_sample_period(problem.scenario(), scenario_cases);
  request.threads = threads;
  request.parts = problem.simulation_count();
  const auto& objectives = problem.spec().objectives;
  const PreparedScenario& scenario = problem.scenario();
  const PartEvaluation evaluate = [&](std::size_t i, std::size_t part,
                                      ClosedLoopSimulator& sim) -> std::optional<std::vector<double>> {
    const PreparedCase& c = problem.simulated_case(part);
    auto controller = make_controller(ControllerSpec{problem.spec().controller, params[i]}, scenario.nominal,
                                      JsonPath{"", "/design"});
    const SimSummary r = sim.run(c.setup(scenario.nominal), *controller, problem.simulation_seed(part));
    if (!r.ok()) return std::nullopt;
    std::vector<double> v;
    for (const ObjectiveSpec& o : objectives) v.push_back(objective_value(o, r.metrics));
    return v;
  };
  const PartCombination aggregate = [&](std::size_t, const std::vector<std::vector<double>>& parts) {
    return aggregate_rows(objectives, parts);
  };
  return certify_fixed_step(request, evaluate, aggregate);
}

}  // namespace

FixedStepCertificate certify_design_params(const DesignProblem& problem, const std::vector<nlohmann::json>& params,
                                           const std::vector<std::string>& roles, int threads) {
  CertificateRequest request;
  request.roles = roles;
  request.fixed_step.assign(roles.size(), std::nullopt);
  return certify_with(problem, std::move(request), params, threads);
}

std::optional<FixedStepCertificate> certify_design(const DesignProblem& problem, const DesignResult& result,
                                                   int threads) {
  if (result.front.empty()) return std::nullopt;
  if (problem.scenario().cases[problem.cases().front()].options.integrator.method != IntegratorMethod::rk4)
    return std::nullopt;

  // Rows of the population with their roles; the chosen point first.
  const auto& pop = result.ga.population;
  const auto labels = problem.objective_labels();
  std::vector<std::vector<double>> front;
  auto objectives_of = [&](std::size_t row) {
    const auto f = pop.f(row);
    return std::vector<double>(f.begin(), f.end());
  };
  auto decisions_of = [&](std::size_t row) {
    const auto x = pop.x(row);
    return std::vector<double>(x.begin(), x.end());
  };
  for (std::size_t row : result.front) front.push_back(objectives_of(row));
  std::vector<std::pair<std::size_t, std::string>> rows = {{result.chosen, "chosen"}};
  rows.emplace_back(result.front[choose_point(front, std::nullopt)], "knee");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < front.size(); ++j)
      if (front[j][i] < front[best][i]) best = j;
    rows.emplace_back(result.front[best], "extreme: " + labels[i]);
  }
  std::vector<std::size_t> unique_rows;
  CertificateRequest request;
  std::vector<std::vector<double>> xs;
  for (const auto& [row, role] : rows) {
    const auto at = std::find(unique_rows.begin(), unique_rows.end(), row);
    if (at != unique_rows.end()) {
      request.roles[static_cast<std::size_t>(at - unique_rows.begin())] += ", " + role;
      continue;
    }
    unique_rows.push_back(row);
    request.roles.push_back(role);
    request.fixed_step.emplace_back(objectives_of(row));
    xs.push_back(decisions_of(row));
  }
  if (result.refined && result.final_x != decisions_of(result.chosen)) {
    request.roles.push_back("chosen, refined");
    request.fixed_step.emplace_back(result.final_result.objectives);
    xs.push_back(result.final_x);
  }
  std::vector<nlohmann::json> params;
  for (const auto& x : xs) params.push_back(problem.layout().parameters(x));
  return certify_with(problem, std::move(request), params, threads);
}

}  // namespace sptune
