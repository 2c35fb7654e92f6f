#include "optim/design_report.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "lib/config/atomic_file.hpp"
#include "lib/config/csv_field.hpp"
#include "lib/config/number_text.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/scenario/gains_file.hpp"
#include "optim/front_choice.hpp"

namespace sptune {
namespace {

// {"<objective label>": value, ...}
nlohmann::json objectives_json(const DesignProblem& problem, const std::vector<double>& values) {
  nlohmann::json o = nlohmann::json::object();
  const auto labels = problem.objective_labels();
  for (std::size_t i = 0; i < labels.size(); ++i) o[labels[i]] = values[i];
  return o;
}

}  // namespace

void write_pareto_csv(const std::filesystem::path& path, const DesignProblem& problem, const DesignResult& r) {
  std::vector<std::string> header = problem.layout().gene_names();
  for (const auto& o : problem.objective_labels()) header.push_back(o);  // e.g. "worst rms_error[x,y,z]"
  header.insert(header.end(), {"violation", "chosen", "role"});
  std::string s = csv_line(header);
  const auto& pop = r.ga.population;
  const bool refined = r.refinement_kept();
  // `chosen` marks the design gains.json holds: the GA's choice, or the row
  // after the front that its refinement found.
  for (std::size_t i : r.front) {
    std::vector<std::string> row;
    for (double x : pop.x(i)) row.push_back(exact_number(x));
    for (double f : pop.f(i)) row.push_back(exact_number(f));
    const bool ga_choice = i == r.chosen;
    row.insert(row.end(), {exact_number(pop.violation[i]), ga_choice && !refined ? "1" : "0",
                           ga_choice ? "ga_choice" : "front"});
    s += csv_line(row);
  }
  if (refined) {
    std::vector<std::string> row;
    for (double x : r.final_x) row.push_back(exact_number(x));
    for (double f : r.final_result.objectives) row.push_back(exact_number(f));
    row.insert(row.end(), {exact_number(r.final_result.violation()), "1", "refined"});
    s += csv_line(row);
  }
  write_file_atomically(path, s);
}

nlohmann::json pareto_json(const DesignProblem& problem, const DesignResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  const auto& pop = r.ga.population;
  const bool refined = r.refinement_kept();
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const auto x = pop.x(i), f = pop.f(i), g = pop.g(i);
    rows.push_back({{"genes", std::vector<double>(x.begin(), x.end())},
                    {"objectives", std::vector<double>(f.begin(), f.end())},
                    {"constraints", std::vector<double>(g.begin(), g.end())},
                    {"violation", std::isfinite(pop.violation[i]) ? nlohmann::json(pop.violation[i]) : nlohmann::json("inf")},
                    {"rank", pop.rank[i]},
                    {"ga_choice", i == r.chosen && !r.front.empty()},
                    {"chosen", i == r.chosen && !r.front.empty() && !refined}});
  }
  nlohmann::json out = {{"gene_names", problem.layout().gene_names()},
                        {"objective_names", problem.objective_labels()},
                        {"constraint_names", problem.constraint_labels()},
                        {"reference_point", r.reference_point},
                        {"population", rows}};
  // The refinement's point is not in the population: it is the chosen design.
  if (refined) out["refined"] = {{"genes", r.final_x}, {"objectives", r.final_result.objectives}, {"chosen", true}};
  return out;
}

nlohmann::json gains_json(const DesignProblem& problem, const DesignResult& r, const PreparedScenario& scenario,
                          const GainsContext& ctx) {
  const ControllerSpec spec{problem.spec().controller, r.final_result.params};
  const nlohmann::json params = normalized_parameters(spec, JsonPath{"", "/design"});
  const nlohmann::json schema = controller_parameter_schema(spec.type);
  nlohmann::json parameters = nlohmann::json::array();
  for (auto it = params.begin(); it != params.end(); ++it) {
    const auto& prop = schema["properties"][it.key()];
    parameters.push_back({{"name", it.key()},
                          {"value", it.value()},
                          {"unit", prop.value("x-unit", "")},
                          {"description", prop.value("description", "")}});
  }
  std::vector<std::string> case_names;
  for (std::size_t k : problem.cases()) case_names.push_back(scenario.cases[k].name);
  nlohmann::json out = {{"schema_version", kGainsSchemaVersion},
                        {"sptune_version", ctx.sptune_version},
                        {"controller", {{"type", spec.type}, {"params", params}}},
                        {"parameters", parameters},
                        {"scenario", ctx.scenario_name},
                        {"scenario_hash", ctx.scenario_hash},
                        {"platform_hash", ctx.platform_hash},
                        {"seed", ctx.seed},
                        {"cases", case_names},
                        {"refined", r.refinement_kept()}};
  if (ctx.interrupted) out["interrupted"] = true;
  out["objectives"] = objectives_json(problem, r.final_result.objectives);
  out["objectives_per_case"] = nlohmann::json::object();
  const auto per_case = problem.objectives_per_case(r.final_result);  // over the design samples, if any
  for (std::size_t k = 0; k < case_names.size(); ++k) {
    nlohmann::json o = objectives_json(problem, per_case[k].first);
    o["status"] = std::string(to_string(per_case[k].second));
    out["objectives_per_case"][case_names[k]] = o;
  }
  out["before_refinement"] = {{"params", r.chosen_result.params},
                              {"objectives", objectives_json(problem, r.chosen_result.objectives)}};
  if (r.refined) {
    out["refinement"] = {{"algorithm", problem.spec().refine.algorithm},
                         {"evaluations", r.refined->evaluations},
                         {"status", r.refined->status},
                         {"scalarisation_before", r.refined->scalar_before},
                         {"scalarisation_after", r.refined->scalar_after},
                         {"improved", r.refined->improved},
                         {"rule", kRefinementRule}};
  }
  return out;
}

void write_history_csv(const std::filesystem::path& path, const DesignResult& r) {
  std::string s = csv_line({"generation", "evaluations", "hypervolume", "front_size", "wall_seconds", "engine_seconds"});
  for (const auto& h : r.ga.summary.history)
    s += csv_line({std::to_string(h.generation), std::to_string(h.evaluations), exact_number(h.hypervolume),
                   std::to_string(h.front_size), exact_number(h.wall_seconds), exact_number(h.engine_seconds)});
  write_file_atomically(path, s);
}

}  // namespace sptune
