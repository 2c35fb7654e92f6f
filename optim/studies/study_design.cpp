#include "optim/studies/study_design.hpp"

#include <algorithm>
#include <filesystem>

#include "lib/config/json_loader.hpp"
#include "optim/design_certificate.hpp"
#include "optim/design_report.hpp"
#include "optim/design_run.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {

StudyDesign run_study_design(const StudyContext& ctx, StudyResult& result, const std::string& preset,
                             const std::string& folder, const QuickDesign& quick) {
  ScenarioSpec spec = thesis_scenario(preset);
  const std::string source = thesis_preset_file(preset);
  // Files the design names are found beside the embedded preset.
  DesignSpec design = load_from_json<DesignSpec>(*spec.design, JsonPath{"<embedded " + source + ">", "/design"});
  design.refine.enabled = false;  // the GA's own knee, as the thesis' GA gave its own point
  if (ctx.quick) {
    design.ga.population = quick.population;
    design.ga.generations = quick.generations;
    spec.simulation.horizon = quick.horizon;
    for (auto& c : spec.cases) c.horizon.reset();
  }
  const PreparedScenario prepared = prepare_scenario(spec, source);
  std::vector<std::size_t> cases(prepared.cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) cases[i] = i;
  const DesignProblem problem(design, prepared, cases, ctx.seed, spec.name,
                              draw_design_samples(spec, source, design, cases, ctx.seed), source);
  DesignRunOptions opt;
  opt.seed = ctx.seed;
  opt.threads = ctx.threads;
  ctx.say(folder + ": GA, population " + std::to_string(design.ga.population) + ", " +
          std::to_string(design.ga.generations) + " generations");
  const DesignResult r = run_design(problem, opt);
  std::filesystem::create_directories(ctx.dir / folder);
  write_pareto_csv(ctx.dir / folder / "pareto.csv", problem, r);
  result.files.push_back(folder + "/pareto.csv");

  StudyDesign out;
  out.objective_labels = problem.objective_labels();
  out.evaluations = r.ga.summary.evaluations;
  out.front_size = r.front.size();
  for (std::size_t i : r.front) {
    const auto f = r.ga.population.f(i);
    out.front.emplace_back(f.begin(), f.end());
  }
  std::sort(out.front.begin(), out.front.end());
  ClosedLoopSimulator sim;
  const CandidateResult hand = problem.evaluate_params(design.params, sim);
  out.hand_objectives = hand.objectives;
  out.hand_feasible = hand.violation() <= 0.0;
  if (!r.front.empty()) {
    out.found = true;
    out.chosen_objectives = r.chosen_result.objectives;
    out.chosen = ControllerSpec{design.controller, r.chosen_result.params, "GA-tuned (sptune reproduce)"};
  }
  if (ctx.certify) {
    if (const auto c = certify_design(problem, r, ctx.threads)) {
      ctx.say(folder + ": " + certificate_summary(*c));
      out.certificate = certificate_json(*c);
      out.certificate.erase("wall_seconds");  // a study's record depends on its inputs only
    } else {
      out.certificate = {{"skipped", "no feasible front, or the preset integrates with CVODE"}};
    }
  }
  return out;
}

nlohmann::json study_design_json(const StudyDesign& d) {
  nlohmann::json j = {{"objectives", d.objective_labels},
          {"hand_tuned", d.hand_objectives},
          {"hand_tuned_feasible", d.hand_feasible},
          {"ga_tuned", d.chosen_objectives},
          {"ga_tuned_params", d.found ? d.chosen.params : nlohmann::json()},
          {"front_size", d.front_size},
          {"evaluations", d.evaluations}};
  if (!d.certificate.is_null()) j["fixed_step_certificate"] = d.certificate;
  return j;
}

void measure_design_objectives(const StudyDesign& d, const std::string& key, StudyResult& result) {
  if (!d.found) return;
  for (std::size_t i = 0; i < d.chosen_objectives.size(); ++i) {
    result.measured[key + ".ga." + std::to_string(i)] = d.chosen_objectives[i];
    result.measured[key + ".hand." + std::to_string(i)] = d.hand_objectives[i];
  }
}

std::vector<ClaimComparison> ga_at_least_hand_rules(const std::string& key, const std::vector<std::string>& objectives) {
  std::vector<ClaimComparison> rules;
  for (std::size_t i = 0; i < objectives.size(); ++i)
    rules.push_back({.what = "the GA's knee no worse than the hand tuning on " + objectives[i],
                     .lhs = key + ".ga." + std::to_string(i), .relation = Relation::less_equal,
                     .rhs = key + ".hand." + std::to_string(i)});
  return rules;
}

}  // namespace sptune
