// ch6-joint-vs-task — thesis section 6.6: the joint-space ISMC of 6.5.1 and
// the task-space ISMC of 6.5.2 under the same conditions, with ideal sensing
// and with leg-length sensors (forward kinematics in the task-space loop).
#include <algorithm>
#include <cmath>
#include <limits>

#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

const std::vector<ComparedController> kControllers = {
    {"jismc", "joint_ismc", {"no_load", "no_load_legs"}},
    {"jismc", "joint_ismc_loaded", {"loaded_200kg", "loaded_200kg_legs"}},
    {"tismc", "task_ismc", {}},
};
const char* kCases[] = {"no_load", "loaded_200kg", "no_load_legs", "loaded_200kg_legs"};

// "Generally": the task ISMC below the joint ISMC in each case, none main.
std::vector<ClaimComparison> task_better_rules() {
  std::vector<ClaimComparison> rules;
  for (const char* k : kCases)
    rules.push_back({.what = std::string("task error below joint error, ") + k,
                     .lhs = std::string("max_translation_error_mm.task.") + k, .relation = Relation::less,
                     .rhs = std::string("max_translation_error_mm.joint.") + k});
  return rules;
}

// "Very small": the joint ISMC's peak force and chattering below half the
// task ISMC's in each case.
std::vector<ClaimComparison> joint_forces_rules() {
  std::vector<ClaimComparison> rules;
  for (const char* k : kCases)
    for (const char* what : {"peak_force", "chattering"})
      rules.push_back({.what = std::string("very small: joint ") + what + " below a fifth of the task one, " + k,
                       .lhs = std::string(what) + ".joint." + k, .relation = Relation::less,
                       .rhs = std::string(what) + ".task." + k, .factor = 0.2});
  return rules;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch6_joint_vs_task");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, kControllers, {.horizon = ctx.quick ? 1.0 : 0.0});

  std::string ev_track, ev_force;
  double worst_um = 0.0, smallest_um = std::numeric_limits<double>::infinity();
  double worst_fine_um = 0.0, smallest_fine_um = std::numeric_limits<double>::infinity();
  for (const char* k : kCases) {
    const SimSummary& j = c.run("jismc", k).summary;
    const SimSummary& t = c.run("tismc", k).summary;
    const double ej = max_translation_error_mm(j), et = max_translation_error_mm(t);
    result.measured[std::string("max_translation_error_mm.task.") + k] = et;
    result.measured[std::string("max_translation_error_mm.joint.") + k] = ej;
    worst_um = std::max({worst_um, ej * 1e3, et * 1e3});
    smallest_um = std::min({smallest_um, ej * 1e3, et * 1e3});
    const double fine_j = max_translation_error_fine_mm(j), fine_t = max_translation_error_fine_mm(t);
    worst_fine_um = std::max({worst_fine_um, fine_j * 1e3, fine_t * 1e3});
    smallest_fine_um = std::min({smallest_fine_um, fine_j * 1e3, fine_t * 1e3});
    ev_track += std::string(ev_track.empty() ? "" : "; ") + k + ": task " + sig(et) + " mm, joint " + sig(ej) + " mm";
    const auto& fj = j.metrics.effort;
    const auto& ft = t.metrics.effort;
    result.measured[std::string("peak_force.joint.") + k] = fj.peak_force;
    result.measured[std::string("peak_force.task.") + k] = ft.peak_force;
    result.measured[std::string("chattering.joint.") + k] = fj.chattering;
    result.measured[std::string("chattering.task.") + k] = ft.chattering;
    ev_force += std::string(ev_force.empty() ? "" : "; ") + k + ": peak |f| joint " + sig(fj.peak_force) +
                " N vs task " + sig(ft.peak_force) + " N, chattering " + sig(fj.chattering, 2) + " vs " +
                sig(ft.chattering, 2) + " N/s";
  }
  result.verdicts["task_tracks_better"] = {"", ev_track};  // decided by the claims' comparisons
  result.verdicts["joint_forces_smaller"] = {"", ev_force};
  result.measured["largest_translation_error_um"] = worst_um;
  result.measured["smallest_translation_error_um"] = smallest_um;
  result.measured["largest_translation_error_fine_um"] = worst_fine_um;
  result.measured["smallest_translation_error_fine_um"] = smallest_fine_um;
  result.verdicts["micro_errors"] = {"",  // decided by the claim's comparisons
                                     "translational error of both controllers, all four cases: largest " +
                                         sig(worst_um) + " µm, smallest " + sig(smallest_um) +
                                         " µm at the samples; with the motion between them, largest " +
                                         sig(worst_fine_um) + " µm, smallest " + sig(smallest_fine_um) + " µm"};
  // 6.5.2.2, Figs. 6.39-6.40: the task ISMC's leg forces, no load and 200 kg, ideal sensing.
  std::string ev_smooth;
  for (const char* k : {"no_load", "loaded_200kg"}) {
    const auto& f = c.run("tismc", k).summary.metrics.effort;
    result.measured[std::string("dominant_force_frequency.task.") + k] = f.dominant_frequency.value_or(std::nan(""));
    result.measured[std::string("chattering_per_peak.task.") + k] = chattering_per_peak(f);
    ev_smooth += std::string(ev_smooth.empty() ? "" : "; ") + k + ": forces peak at " +
                 (f.dominant_frequency ? sig(*f.dominant_frequency, 3) : std::string("—")) + " Hz, chattering " +
                 sig(f.chattering, 2) + " N/s for a peak of " + sig(f.peak_force) + " N";
  }
  result.verdicts["task_forces_below_50hz"] = {"", ev_smooth};
  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s, both ISMCs, ideal and leg sensing"));
  result.details["runs"] = comparison_details(c);

  for (const char* k : {"loaded_200kg", "loaded_200kg_legs"}) {
    PlotSpec p{std::string("tracking error x, ") + k + ": joint vs task ISMC", "t (s)", "µm", {}};
    for (const char* label : {"jismc", "tismc"})
      p.series.push_back({ctx.dir / c.run(label, k).trace_file, "1", "($" + std::to_string(trace_column("e_x")) + "*1e6)",
                          label});
    ctx.render(result, std::string("error-x-") + k + ".svg", plot_script(p));
    PlotSpec f{std::string("leg force f1, ") + k + ": joint vs task ISMC", "t (s)", "kN", {}};
    for (const char* label : {"jismc", "tismc"})
      f.series.push_back({ctx.dir / c.run(label, k).trace_file, "1", "($" + std::to_string(trace_column("f1")) + "*1e-3)",
                          label});
    ctx.render(result, std::string("force-f1-") + k + ".svg", plot_script(f));
  }
  return result;
}

}  // namespace

StudyDefinition ch6_joint_vs_task_study() {
  return {
      .name = "ch6-joint-vs-task",
      .section = "6.6",
      .title = "Joint-space vs task-space ISMC under the same conditions",
      .conditions =
          "Scenario `scenarios/thesis/ch6_joint_vs_task.json`: `ch5_fast`, 5 s, Ts = 0.1 ms, seed 1; no load without "
          "friction and 200 kg with friction (5.64), a 50 N leg disturbance and a 20 N backlash dead band; each with ideal sensing and with "
          "leg-length sensors (`legs`: 1 µm resolution, warm-started Newton-Raphson FK in the loop, rates by "
          "differences low-passed at 0.5 ms). Presets: `joint_ismc` (Gs1 500; `joint_ismc_loaded`, Gs1 1000, with "
          "the load, as in Tables 6.1/6.2) and `task_ismc` ((6.59)-(6.62), φ = 0.01).",
      .figures = {},
      .claims = {{"task_tracks_better", "6.6 text",
                  "The task-space ISMC generally tracks better than the joint-space ISMC.",
                  "Where the joint-space ISMC tracks better, its nominal-model feed-forward already cancels most of "
                  "the dynamics and its switching acts per leg; with leg sensors the task-space law also carries "
                  "the FK and differentiation error.",
                  task_better_rules()},
                 {"joint_forces_smaller", "6.6 text",
                  "The joint-space control forces are very small compared with the task-space ones.",
                  "The peak forces of both are set by the same feed-forward of the fast trajectory, and the joint "
                  "ones are about a third of the task ones, smaller but not 'very small'; what differs most is the "
                  "chattering of the switching term, where only some cases reach a fifth.",
                  joint_forces_rules()},
                 {"micro_errors", "6.6 text", "The tracking errors are of the order of micrometres.",
                  "With ideal sensing and no load the task ISMC's error at the samples is far below a micrometre "
                  "(the sampled loop sits on its surface); with leg sensors, quantisation and filtered "
                  "differentiation raise the errors to micrometres.",
                  {{.what = "micrometres, not more: the largest error below 100 µm", .lhs = "largest_translation_error_um",
                    .relation = Relation::less, .factor = 100.0, .main = true},
                   {.what = "micrometres, not less: the smallest error above 0.1 µm", .lhs = "smallest_translation_error_um",
                    .relation = Relation::greater, .factor = 0.1},
                   {.what = "between the samples too: the largest intersample error below 100 µm",
                    .lhs = "largest_translation_error_fine_um", .relation = Relation::less, .factor = 100.0},
                   {.what = "between the samples too: the smallest intersample error above 0.1 µm",
                    .lhs = "smallest_translation_error_fine_um", .relation = Relation::greater, .factor = 0.1}}},
                 {"task_forces_below_50hz", "6.5.2.2 text, Figs. 6.39-6.40",
                  "The task-space ISMC's control force is smooth without any chattering; its initial swing has a "
                  "frequency below 50 Hz.",
                  "The force frequency is where the spectrum of the six leg forces (mean removed, whole run) peaks "
                  "(docs/metrics.md); smooth is read as in ch5-controllers (variation per second below 100 times the "
                  "peak).",
                  {{.what = "below 50 Hz with 200 kg (Figs. 6.39-6.40)", .lhs = "dominant_force_frequency.task.loaded_200kg",
                    .relation = Relation::less, .factor = 50.0, .main = true},
                   {.what = "below 50 Hz with no load", .lhs = "dominant_force_frequency.task.no_load",
                    .relation = Relation::less, .factor = 50.0},
                   smooth_forces_rule("smooth with 200 kg: variation per second below 100 times the peak",
                                      "chattering_per_peak.task.loaded_200kg"),
                   smooth_forces_rule("smooth with no load: variation per second below 100 times the peak",
                                      "chattering_per_peak.task.no_load")}}},
      .run = run,
  };
}

}  // namespace sptune
