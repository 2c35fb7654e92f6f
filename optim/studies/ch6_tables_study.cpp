// ch6-tables — thesis Tables 6.1 and 6.2: task-space percent tracking errors
// of PID, the simple SMC and the joint-space ISMC on the fast trajectory, no
// load without friction and 200 kg with friction and disturbance; the other
// thesis presets run alongside for sptune's own table, and the task-space
// ISMC against the simple task-space SMC (6.5.2.2).
#include <algorithm>
#include <cmath>

#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/percent_error_table.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

const char* kPidZ =
    "The thesis does not say how it normalises z and the angles (its heave amplitude '400 mm' fits none of its "
    "formulas; a project decision), and it measured task-space errors through a numerical FK estimate whose own error it "
    "mentions for the angles; x and y, normalised the same way by both, agree.";
const char* kIsmc =
    "sptune measures the true pose at the samples with ideal sensing at Ts = 0.1 ms; the thesis measured through "
    "numerical FK and differentiated rates in Simulink. The sampled ISMC with φ = 0.01 keeps the errors far smaller "
    "here, at the price of leg-force chattering (see the chattering column).";

const char* kSmc =
    "The simple SMC shares the joint ISMC's nominal-model feed-forward and switching gain (K = 6000, Gs1 = 500; "
    "the boundary layer 0.01 is sptune's, the ISMC's φ). Its sampled switching loop is past its discrete stability "
    "limit and chatters at the sample rate in both cases (see the chattering column); the limit cycle is larger on "
    "the lighter, unloaded platform, so sptune's error is smaller with the load than without, where the thesis' "
    "grows. Ideal sensing keeps both far below the thesis' figures, which were measured through numerical FK.";
const char* kIsmcLoaded =
    "With 200 kg the joint ISMC does not chatter (its force spectrum peaks at the trajectory's 0.9 Hz): its error "
    "is what the integral surface leaves of the payload the nominal model lacks, measured ideally at the samples. "
    "The thesis measured through numerical FK and differentiated rates in Simulink.";

// The thesis' percent errors, typed once.
const std::vector<PercentErrorRow> kThesis = {
    {"pid", "no_load", "PID", "Table 6.1", 3.5, 3.65, 2.0, 1.0, 1.0, 1e-3, "", kPidZ},
    {"smc", "no_load", "simple SMC", "Table 6.1", 0.5, 0.5, 0.05, 0.133, 0.133, 1.2e-3, kSmc, kSmc},
    {"jismc", "no_load", "joint ISMC", "Table 6.1", 0.25, 0.25, 0.05, 0.067, 0.067, 2e-4, kIsmc, kIsmc},
    {"pid", "loaded_200kg", "PID", "Table 6.2", 26.8, 27.7, 21.33, 21.2, 25.4, 0.007, "", kPidZ},
    {"smc", "loaded_200kg", "simple SMC", "Table 6.2", 4.0, 4.7, 0.33, 1.27, 1.27, 2e-3, kSmc, kSmc},
    {"jismc", "loaded_200kg", "joint ISMC", "Table 6.2", 0.31, 0.31, 0.0978, 0.202, 0.084, 1.78e-4, kIsmcLoaded,
     kIsmcLoaded},
};

const std::vector<ComparedController> kControllers = {
    {"pid", "pid_table_6_1", {"no_load"}},
    {"pid", "pid_table_5_2", {"loaded_200kg"}},
    {"smc", "joint_smc_table_6_1", {}},
    {"jismc", "joint_ismc", {"no_load"}},
    {"jismc", "joint_ismc_loaded", {"loaded_200kg"}},
    {"jismc_fc", "joint_ismc_loaded_friction_compensated", {"loaded_200kg"}},
    {"tismc", "task_ismc", {}},
    {"tsmc", "task_smc", {}},
    {"pid_ga", "pid_ga", {}},
};

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch6_tables");
  const ControllerComparison c =
      compare_controllers(ctx, result, scenario, kControllers, {.traces = false, .horizon = ctx.quick ? 1.0 : 0.0});
  measure_percent_errors(kThesis, c, result);
  // Claims of 6.4's text.
  const auto ex = [&](const char* label, const char* case_name) {
    return c.run(label, case_name).summary.metrics.thesis_error[0];
  };
  // The numbers the claims' declared comparisons read.
  const double gain_pid = ex("pid", "no_load") / ex("jismc", "no_load");
  const double pid_growth = ex("pid", "loaded_200kg") / ex("pid", "no_load");
  const double ismc_growth = ex("jismc", "loaded_200kg") / ex("jismc", "no_load");
  const double gain_smc = ex("smc", "no_load") / ex("jismc", "no_load");
  const double smc_growth = ex("smc", "loaded_200kg") / ex("smc", "no_load");
  result.measured["x_error_smc_over_ismc_no_load"] = gain_smc;
  result.measured["x_error_growth_smc"] = smc_growth;
  result.measured["x_error_pid_over_ismc_no_load"] = gain_pid;
  result.measured["x_error_growth_pid"] = pid_growth;
  result.measured["x_error_growth_ismc"] = ismc_growth;
  result.verdicts["ismc_15x_pid"] = {"", "x error PID / joint ISMC, no load = " + sig(gain_pid)};
  result.verdicts["ismc_12x_smc"] = {"", "x error simple SMC / joint ISMC, no load = " + sig(gain_smc)};
  result.verdicts["load_growth"] = {"", "x error loaded / no load: PID " + sig(pid_growth) + "x (thesis 9x), simple SMC " +
                                            sig(smc_growth) + "x (thesis 8x), joint ISMC " + sig(ismc_growth) +
                                            "x (thesis 1.24x)"};
  // Figs. 6.20-6.25: with the load, the ISMC's forces against the simple SMC's.
  const auto& fi = c.run("jismc", "loaded_200kg").summary.metrics.effort;
  const auto& fs = c.run("smc", "loaded_200kg").summary.metrics.effort;
  result.measured["chattering.jismc.loaded_200kg"] = fi.chattering;
  result.measured["chattering.smc.loaded_200kg"] = fs.chattering;
  const double fi_per_peak = chattering_per_peak(fi);
  result.measured["chattering_per_peak.jismc.loaded_200kg"] = fi_per_peak;
  result.verdicts["smooth_reduced_chattering"] = {
      "", "200 kg: chattering joint ISMC " + sig(fi.chattering, 2) + " N/s vs simple SMC " + sig(fs.chattering, 2) +
              " N/s; ISMC peak |f| " + sig(fi.peak_force) + " N (" + sig(fi_per_peak, 2) +
              " per second of the peak)"};
  // 6.5.2.2, Figs. 6.26-6.38: the task-space ISMC against the simple task-space SMC.
  std::string ev_task;
  for (const char* k : {"no_load", "loaded_200kg"}) {
    const SimSummary& i = c.run("tismc", k).summary;
    const SimSummary& t = c.run("tsmc", k).summary;
    result.measured[std::string("max_translation_error_fine_mm.tismc.") + k] = max_translation_error_fine_mm(i);
    result.measured[std::string("max_translation_error_fine_mm.tsmc.") + k] = max_translation_error_fine_mm(t);
    result.measured[std::string("chattering.tismc.") + k] = i.metrics.effort.chattering;
    result.measured[std::string("chattering.tsmc.") + k] = t.metrics.effort.chattering;
    ev_task += std::string(ev_task.empty() ? "" : "; ") + k + ": max x, y, z error with the intersamples, task ISMC " +
               sig(max_translation_error_fine_mm(i)) + " mm vs simple task SMC " + sig(max_translation_error_fine_mm(t)) +
               " mm; chattering " + sig(i.metrics.effort.chattering, 2) + " vs " + sig(t.metrics.effort.chattering, 2) +
               " N/s";
  }
  result.verdicts["task_ismc_beats_simple_smc"] = {"", ev_task};
  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s, every preset, both cases"));
  result.details["runs"] = comparison_details(c);
  return result;
}

}  // namespace

StudyDefinition ch6_tables_study() {
  return {
      .name = "ch6-tables",
      .section = "6.5.1.2 (joint-space ISMC), Tables 6.1 and 6.2",
      .title = "Percent tracking errors of PID and the joint-space ISMC, no load and full load",
      .conditions =
          "Scenario `scenarios/thesis/ch6_tables.json`: trajectory `ch5_fast` ((5.16) as in 5.3.3), 5 s, Ts = 0.1 ms, "
          "RK4 plant, ideal measurement, errors from the true pose at the samples, max over t ≥ 0.2 s, in percent of "
          "max |reference − home| (yaw absolute, as the thesis tables give it). `no_load`: no payload, no friction. "
          "`loaded_200kg`: 200 kg (uniform disc), friction (5.64) k_v = 50, k_c = 20, 50 N uniform leg disturbance, 20 N backlash dead band (5.3.3; docs/decisions.md), "
          "seed 1. Presets: PID `pid_table_6_1` (Kd 5e3) no load and `pid_table_5_2` (Kd 1e4) loaded, as the tables "
          "give them; simple SMC `joint_smc_table_6_1` (S = Gs1 e + ė on the legs, Gs1 = 500, K = 6000 as the "
          "tables, boundary layer 0.01, with the same nominal feed-forward); joint ISMC `joint_ismc` (Gs1 500) and "
          "`joint_ismc_loaded` (Gs1 1000). The thesis adds a 'fuzzy friction estimator' to the ISMC (6.5.1) but gives "
          "neither its inputs, rules, membership functions nor gains, so sptune does not invent one: the row "
          "`jismc_fc` (`joint_ismc_loaded_friction_compensated`) compensates the friction with the plant's own "
          "coefficients (5.64) on the measured leg rates, the best any estimator could do, and shows what "
          "friction estimation can add at most. ch5_fast has β ≡ 0, so "
          "pitch has no range of its own: its error is in percent of the roll range, the scale the tables' pitch "
          "figures share with their roll ones in most rows.",
      .figures = percent_error_figures(kThesis),
      .claims = {{"ismc_15x_pid", "6.5.1.2 text",
                  "No-load tracking error improves by more than 15 times with the ISMC compared with PID.",
                  "The ISMC is far better than 15x here for the reason given for its errors above.",
                  {{.what = "x error of PID over the joint ISMC's, no load, above 15", .lhs = "x_error_pid_over_ismc_no_load",
                    .relation = Relation::greater, .factor = 15.0, .main = true}}},
                 {"ismc_12x_smc", "6.5.1.2 text",
                  "No-load tracking error improves by 12 times with the ISMC compared with the simple SMC.",
                  "The ISMC is far better than 12 times here: with ideal sensing and no load its error at the "
                  "samples is sub-nanometre, the sampled loop sitting on its surface, while the simple SMC's limit "
                  "cycle leaves micrometres. The factor is set by sptune's ideal sampling, not by the thesis' regime.",
                  {{.what = "about 12 times: at least 6 (half)",
                    .lhs = "x_error_smc_over_ismc_no_load", .relation = Relation::greater_equal, .factor = 6.0,
                    .main = true},
                   {.what = "about 12 times: at most 24 (twice)", .lhs = "x_error_smc_over_ismc_no_load",
                    .relation = Relation::less_equal, .factor = 24.0, .main = true}}},
                 {"load_growth", "6.5.1.2 text",
                  "With full load and friction the PID error grows about 9 times and the ISMC error only 1.24 times.",
                  "sptune's no-load ISMC error is tiny (ideal sensing, no friction), so under load it grows by "
                  "thousands of times, not 1.24: the ISMC's robustness to the load that the claim is about is not "
                  "reproduced, while the PID's growth is.",
                  {{.what = "the ISMC error grows only slightly: at most 2.5x (thesis 1.24x)", .lhs = "x_error_growth_ismc",
                    .relation = Relation::less_equal, .factor = 2.5, .main = true},
                   {.what = "the PID error grows about 9x: at least 4.5x", .lhs = "x_error_growth_pid",
                    .relation = Relation::greater_equal, .factor = 4.5},
                   {.what = "the PID error grows about 9x: at most 18x", .lhs = "x_error_growth_pid",
                    .relation = Relation::less_equal, .factor = 18.0},
                   {.what = "the simple SMC error grows about 8x: at least 4x", .lhs = "x_error_growth_smc",
                    .relation = Relation::greater_equal, .factor = 4.0},
                   {.what = "the simple SMC error grows about 8x: at most 16x", .lhs = "x_error_growth_smc",
                    .relation = Relation::less_equal, .factor = 16.0}}},
                 {"smooth_reduced_chattering", "6.5.1.2 text, Figs. 6.20-6.25",
                  "With full load the ISMC's control signal is smooth and its chattering is reduced.",
                  "Reduced is read against the simple SMC of the same tables, with the same switching gain, and "
                  "reduced it is, by far. Smooth, by the reading every force claim uses (docs/reproduce.md), it is "
                  "not: the forces follow the trajectory (their spectrum peaks at its frequency), but the "
                  "switching term adds a fast variation of small amplitude on top.",
                  {{.what = "reduced: the joint ISMC's chattering below the simple SMC's (200 kg)",
                    .lhs = "chattering.jismc.loaded_200kg", .relation = Relation::less,
                    .rhs = "chattering.smc.loaded_200kg", .main = true},
                   smooth_forces_rule("smooth: the forces' variation per second below 100 times their peak (200 kg)",
                                      "chattering_per_peak.jismc.loaded_200kg")}},
                 {"task_ismc_beats_simple_smc", "6.5.2.2 text, Figs. 6.26-6.38",
                  "The task-space ISMC tracks far better than the simple task-space SMC, with smoother control "
                  "signals: below 0.05 mm in every direction with no load, within ±0.1 mm with 200 kg.",
                  "The thesis does not give its simple task SMC's 'best gain values'; sptune's is the task SMC of "
                  "5.1.4 (`task_smc`). The errors here include the motion between the samples.",
                  {{.what = "far better with no load: a tenth of the simple SMC's error or less",
                    .lhs = "max_translation_error_fine_mm.tismc.no_load", .relation = Relation::less_equal,
                    .rhs = "max_translation_error_fine_mm.tsmc.no_load", .factor = 0.1, .main = true},
                   {.what = "far better with 200 kg: a tenth of the simple SMC's error or less",
                    .lhs = "max_translation_error_fine_mm.tismc.loaded_200kg", .relation = Relation::less_equal,
                    .rhs = "max_translation_error_fine_mm.tsmc.loaded_200kg", .factor = 0.1, .main = true},
                   {.what = "smoother with no load: less chattering than the simple SMC", .lhs = "chattering.tismc.no_load",
                    .relation = Relation::less, .rhs = "chattering.tsmc.no_load"},
                   {.what = "smoother with 200 kg: less chattering than the simple SMC",
                    .lhs = "chattering.tismc.loaded_200kg", .relation = Relation::less, .rhs = "chattering.tsmc.loaded_200kg"},
                   {.what = "below 0.05 mm in every direction with no load", .lhs = "max_translation_error_fine_mm.tismc.no_load",
                    .relation = Relation::less, .factor = 0.05},
                   {.what = "within 0.1 mm with 200 kg", .lhs = "max_translation_error_fine_mm.tismc.loaded_200kg",
                    .relation = Relation::less_equal, .factor = 0.1}}}},
      .run = run,
  };
}

}  // namespace sptune
