// ch5-fsmc — thesis 5.2.3, Figs. 5.10-5.15: the fuzzy SMC against the fuzzy
// SMC with integral loop (FSMCIP), with the gains of (5.27)-(5.29), without
// load on both trajectories the thesis numbers (5.16) (Figs. 5.10-5.12,
// tracking; the circle of 5.1.4 is the one 5.2.3 names) and on the helix
// with 200 kg (Figs. 5.14-5.15, leg forces and chattering); each also with
// its fuzzy switching tuned by the GA.
#include <algorithm>

#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_design.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

const std::vector<std::string> kDesignObjectives = {"worst RMS error", "worst chattering"};

std::string ga_verdict_evidence(const StudyDesign& d) {
  return "worst RMS error " + sig(d.hand_objectives[0] * 1e3) + " mm (hand) vs " + sig(d.chosen_objectives[0] * 1e3) +
         " mm (GA), worst chattering " + sig(d.hand_objectives[1], 2) + " vs " + sig(d.chosen_objectives[1], 2) +
         " N/s (" + std::to_string(d.evaluations) + " evaluations, 3 s)";
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const StudyDesign fsmc_ga = run_study_design(ctx, result, "thesis/ch5_task_fsmc_5_2_design", "ga-fsmc");
  const StudyDesign pi_ga = run_study_design(ctx, result, "thesis/ch5_task_fsmc_pi_design", "ga-fsmcip");
  std::vector<ComparedController> controllers = {{"fsmc", "task_fsmc_5_2", {}, {}}, {"fsmcip", "task_fsmc_pi", {}, {}}};
  if (fsmc_ga.found) controllers.push_back({"fsmc_ga", "GA-tuned switching (ga-fsmc/pareto.csv)", {}, fsmc_ga.chosen});
  if (pi_ga.found) controllers.push_back({"fsmcip_ga", "GA-tuned switching (ga-fsmcip/pareto.csv)", {}, pi_ga.chosen});

  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch5_fsmc");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, controllers, {.horizon = ctx.quick ? 0.5 : 0.0});

  // Figs. 5.10-5.12: FSMCIP "slightly better" in tracking, decided by the
  // claim's comparisons on both (5.16) trajectories.
  const auto err = [&](const char* label, const char* k) { return max_translation_error_mm(c.run(label, k).summary); };
  std::string tracking;
  for (const char* k : {"circle_no_load", "fast_no_load"}) {
    const double ef = err("fsmc", k), ep = err("fsmcip", k);
    result.measured[std::string("max_translation_error_mm.fsmc.") + k] = ef;
    result.measured[std::string("max_translation_error_mm.fsmcip.") + k] = ep;
    tracking += std::string(tracking.empty() ? "" : "; ") + k + ": FSMC " + sig(ef) + " mm, FSMCIP " + sig(ep) +
                " mm (" + sig(100.0 * (1.0 - ep / ef)) + " % less)";
  }
  result.verdicts["fsmcip_tracks_better"] = {"", "max translational error after 0.2 s, " + tracking};
  // Figs. 5.14-5.15: on the loaded helix, the FSMC has bigger, chattering forces.
  const auto& ff = c.run("fsmc", "helix_loaded_200kg").summary.metrics.effort;
  const auto& fp = c.run("fsmcip", "helix_loaded_200kg").summary.metrics.effort;
  result.measured["peak_force.fsmc.helix_loaded_200kg"] = ff.peak_force;
  result.measured["peak_force.fsmcip.helix_loaded_200kg"] = fp.peak_force;
  result.measured["chattering.fsmc.helix_loaded_200kg"] = ff.chattering;
  result.measured["chattering.fsmcip.helix_loaded_200kg"] = fp.chattering;
  result.verdicts["fsmcip_smoother"] = {
      "", "helix, 200 kg: peak |f| FSMC " + sig(ff.peak_force) + " N vs FSMCIP " + sig(fp.peak_force) +
              " N; chattering " + sig(ff.chattering, 2) + " vs " + sig(fp.chattering, 2) + " N/s (" +
              sig(100.0 * (1.0 - fp.chattering / ff.chattering)) + " % less)"};
  for (const auto* d : {&fsmc_ga, &pi_ga}) {
    const std::string key = d == &fsmc_ga ? "ga_fsmc" : "ga_fsmcip";
    measure_design_objectives(*d, key, result);
    result.verdicts[key] = {"", d->found ? ga_verdict_evidence(*d) : "the GA found no feasible design"};
  }
  result.details["ga_fsmc"] = study_design_json(fsmc_ga);
  result.details["ga_fsmcip"] = study_design_json(pi_ga);
  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s, peak force and chattering"));
  result.details["runs"] = comparison_details(c);

  const char* dofs[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    PlotSpec p{std::string("tracking error ") + dofs[i] + ", ch5_circle, no load (thesis Fig. 5." +
                   std::to_string(10 + i) + ")",
               "t (s)", "mm", {}};
    for (const auto& cc : controllers)
      p.series.push_back({ctx.dir / c.run(cc.label, "circle_no_load").trace_file, "1",
                          "($" + std::to_string(trace_column(std::string("e_") + dofs[i])) + "*1e3)", cc.label});
    ctx.render(result, std::string("error-") + dofs[i] + "-circle_no_load.svg", plot_script(p));
  }
  for (const auto& cc : controllers) {
    PlotSpec f{"leg forces, " + cc.label + ", helix, 200 kg (thesis Figs. 5.14-5.15)", "t (s)", "kN", {}};
    f.series = leg_force_series(ctx.dir / c.run(cc.label, "helix_loaded_200kg").trace_file);
    ctx.render(result, "forces-" + cc.label + "-helix_loaded_200kg.svg", plot_script(f));
  }
  return result;
}

}  // namespace

StudyDefinition ch5_fsmc_study() {
  return {
      .name = "ch5-fsmc",
      .section = "5.2.3, Figs. 5.10-5.15",
      .title = "Fuzzy SMC vs fuzzy SMC with integral loop (FSMCIP)",
      .conditions =
          "Scenario `scenarios/thesis/ch5_fsmc.json`: without load on `ch5_circle` (the first (5.16), of 5.1.4: "
          "'the same type of desired trajectory used in previous section') and on `ch5_fast` (the thesis numbers it "
          "(5.16) too, in 5.3.3), and the helix (4.6)-(4.8) with 200 kg, all with the actuator friction (5.64), 5 s, Ts = 0.1 ms (the thesis' fixed step), ideal measurement, "
          "seed 1. Controllers: `task_fsmc_5_2` (Λ = 6, K = 6000 of (5.27)-(5.28)) and `task_fsmc_pi` (the same "
          "and K_I = 5000, (5.29)), both with the 7-term switching of 5.1.3 on s / s_scale, s_scale = 0.05 "
          "(ours); and each with s_scale and the S/U breakpoints (symmetric) tuned by the GA "
          "(`scenarios/thesis/ch5_task_fsmc_5_2_design.json`, `..._pi_design.json`: both cases, 3 s, population "
          "16, 8 generations, worst-case RMS error and chattering; the knee). The thesis gives no numbers for these "
          "figures, only its reading of them: the claims below.",
      .figures = {},
      .claims = {{"fsmcip_tracks_better", "5.2.3 text, Figs. 5.10-5.12",
                  "FSMCIP tracks the trajectory (5.16) slightly better than the FSMC.", "",
                  {{.what = "FSMCIP's max translational error below the FSMC's on the trajectory of 5.1.4 (ch5_circle, "
                            "no load)",
                    .lhs = "max_translation_error_mm.fsmcip.circle_no_load", .relation = Relation::less,
                    .rhs = "max_translation_error_mm.fsmc.circle_no_load", .main = true},
                   {.what = "the same on the other (5.16), ch5_fast (no load)",
                    .lhs = "max_translation_error_mm.fsmcip.fast_no_load", .relation = Relation::less,
                    .rhs = "max_translation_error_mm.fsmc.fast_no_load"}}},
                 {"fsmcip_smoother", "5.2.3 text, Figs. 5.14-5.15",
                  "On the helix with 200 kg the FSMC has bigger control signals with more chattering than FSMCIP.",
                  "sptune's FSMC does not chatter on the loaded helix: with 200 kg the platform's inertia keeps the "
                  "sampled switching loop below its stability limit (docs/fuzzy.md), and the forces vary only as the "
                  "trajectory asks. So there is no chatter for the integral loop to remove, and K_I = 5000 adds only "
                  "a slow correction of the payload's weight. The thesis itself notes that its numerically "
                  "differentiated velocities were 'initially very big'; this study measures ideally.",
                  {{.what = "bigger control signals: FSMCIP's peak force at most 0.9 of the FSMC's",
                    .lhs = "peak_force.fsmcip.helix_loaded_200kg", .relation = Relation::less_equal,
                    .rhs = "peak_force.fsmc.helix_loaded_200kg", .factor = 0.9, .main = true},
                   {.what = "more chattering: FSMCIP's chattering at most 0.9 of the FSMC's",
                    .lhs = "chattering.fsmcip.helix_loaded_200kg", .relation = Relation::less_equal,
                    .rhs = "chattering.fsmc.helix_loaded_200kg", .factor = 0.9, .main = true}}},
                 {"ga_fsmc", "issue of sptune",
                  "A GA tuning of the FSMC's switching (scale and membership functions) does at least as well as "
                  "the hand tuning on the same worst-case objectives.",
                  "Not a thesis claim: the thesis tuned its switching by hand.",
                  ga_at_least_hand_rules("ga_fsmc", kDesignObjectives)},
                 {"ga_fsmcip", "issue of sptune",
                  "The same for FSMCIP.", "Not a thesis claim: the thesis tuned its switching by hand.",
                  ga_at_least_hand_rules("ga_fsmcip", kDesignObjectives)}},
      .run = run,
  };
}

}  // namespace sptune
