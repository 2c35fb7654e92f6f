// ch4-fuzzy-pid — thesis chapter 4 (4.3): the independent-leg PID against
// the fuzzy-tuned PID on the helix (4.6)-(4.8), joint-space errors (Figs.
// 4.7-4.8) and task-space errors (Figs. 4.9-4.10), with the thesis'
// hand-tuned fuzzy part and with one tuned by the GA.
#include <algorithm>
#include <cmath>

#include "lib/model/leg_kinematics.hpp"
#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_design.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

constexpr double kSettle = 0.2;  // s: errors after the start-up transient, as the other studies

// Max over the legs of |q(X_d) - q(X)| along a trace, t >= kSettle.
double max_leg_error(const TraceRecorder& trace, const Platform& geometry) {
  double m = 0.0;
  for (const auto& row : trace.rows())
    if (row.t >= kSettle)
      m = std::max(m, (leg_lengths(geometry, row.ref) - leg_lengths(geometry, row.pose)).cwiseAbs().maxCoeff());
  return m;
}

// The leg errors of a trace as CSV (µm), for the figures.
std::string leg_error_csv(const TraceRecorder& trace, const Platform& geometry) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "t,e1,e2,e3,e4,e5,e6\n";
  for (const auto& row : trace.rows()) {
    const Vec6 e = leg_lengths(geometry, row.ref) - leg_lengths(geometry, row.pose);
    csv << row.t;
    for (int i = 0; i < 6; ++i) csv << "," << e[i];
    csv << "\n";
  }
  return csv.str();
}

const char* kJoint =
    "The thesis does not give its Simulink step, its blend coefficients or its tuner's membership functions (Figs. "
    "4.3-4.5 are not legible), and sptune's fuzzy PID needs input scales and an alpha scale the thesis never states "
    "(docs/fuzzy.md); errors are read here as max |e| after 0.2 s from the recorded trace.";
const char* kTask =
    "As for the joint errors; the thesis also measured the task-space error through its numerical FK while sptune "
    "reads the true pose.";

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const StudyDesign tuned = run_study_design(ctx, result, "thesis/ch4_fuzzy_pid_design", "ga-fuzzy-pid", {.horizon = 0.1});
  std::vector<ComparedController> controllers = {{"pid", "pid_ch4", {}, {}}, {"fuzzy_pid", "fuzzy_pid", {}, {}}};
  if (tuned.found) controllers.push_back({"fuzzy_pid_ga", "GA-tuned fuzzy part (ga-fuzzy-pid/pareto.csv)", {}, tuned.chosen});

  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch4_fuzzy_pid");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, controllers, {.horizon = ctx.quick ? 0.25 : 0.0});
  std::map<std::string, double> joint, task;
  for (const auto& r : c.runs) {
    const std::string key = r.label + "." + r.case_name;
    joint[key] = r.summary.ok() ? max_leg_error(*r.trace, scenario.nominal) * 1e6 : NAN;
    task[key] = r.summary.ok() ? max_translation_error_mm(r.summary) * 1e3 : NAN;
    ctx.write(result, "legs-" + r.label + "-" + r.case_name + ".csv", leg_error_csv(*r.trace, scenario.nominal));
  }
  result.measured["joint.pid"] = joint["pid.no_load"];
  result.measured["joint.fuzzy"] = joint["fuzzy_pid.no_load"];
  result.measured["task.pid"] = task["pid.no_load"];
  result.measured["task.fuzzy"] = task["fuzzy_pid.no_load"];

  // "improved by 50 %": the fuzzy PID's errors below the PID's, per case.
  std::string ev;
  int better = 0, total = 0;
  for (const char* k : {"no_load", "loaded_200kg"}) {
    const double jp = joint[std::string("pid.") + k], jf = joint[std::string("fuzzy_pid.") + k];
    const double tp = task[std::string("pid.") + k], tf = task[std::string("fuzzy_pid.") + k];
    better += (jf < jp) + (tf < tp);
    total += 2;
    ev += std::string(ev.empty() ? "" : "; ") + k + ": joint " + sig(jp) + " → " + sig(jf) + " µm (" +
          sig(100.0 * (1.0 - jf / jp)) + " % less), task " + sig(tp) + " → " + sig(tf) + " µm (" +
          sig(100.0 * (1.0 - tf / tp)) + " % less)";
  }
  result.measured["joint.pid.loaded"] = joint["pid.loaded_200kg"];
  result.measured["joint.fuzzy.loaded"] = joint["fuzzy_pid.loaded_200kg"];
  result.measured["task.pid.loaded"] = task["pid.loaded_200kg"];
  result.measured["task.fuzzy.loaded"] = task["fuzzy_pid.loaded_200kg"];
  result.verdicts["fuzzy_better"] = {"",  // decided by the claim's comparisons
                                     std::to_string(better) + " of " + std::to_string(total) +
                                         " errors smaller with the fuzzy-tuned PID. " + ev};
  // "a control signal similar to the simple PID's in smoothness and magnitude".
  const auto& ep = c.run("pid", "no_load").summary.metrics.effort;
  const auto& ef = c.run("fuzzy_pid", "no_load").summary.metrics.effort;
  const double peak_ratio = ef.peak_force / ep.peak_force, chat_ratio = ef.chattering / ep.chattering;
  result.measured["peak_force_ratio.fuzzy_over_pid"] = peak_ratio;
  result.measured["chattering_ratio.fuzzy_over_pid"] = chat_ratio;
  result.verdicts["similar_forces"] = {"",  // decided by the claim's comparisons
                                       "no load: peak |f| " + sig(ep.peak_force) + " → " + sig(ef.peak_force) +
                                           " N, chattering " + sig(ep.chattering, 2) + " → " + sig(ef.chattering, 2) +
                                           " N/s"};
  // The GA's fuzzy part against the thesis' on the design's own objectives.
  measure_design_objectives(tuned, "ga_tuning", result);
  result.verdicts["ga_tuning"] = {
      "", tuned.found ? "on the design's cases (2.5 s): worst RMS error " + sig(tuned.hand_objectives[0] * 1e6) +
                            " µm (hand) vs " + sig(tuned.chosen_objectives[0] * 1e6) + " µm (GA), worst chattering " +
                            sig(tuned.hand_objectives[1], 2) + " vs " + sig(tuned.chosen_objectives[1], 2) + " N/s; " +
                            std::to_string(tuned.evaluations) + " evaluations, " + std::to_string(tuned.front_size) +
                            " front points"
                      : "the GA found no feasible design"};
  result.details["ga_design"] = study_design_json(tuned);

  StudyTable t{"Max errors after 0.2 s: joint space (largest leg, µm) and task space (largest of x, y, z, µm)",
               {"controller", "case", "status", "joint (µm)", "task (µm)", "peak |f| (N)", "chattering (N/s)"},
               {}};
  for (const auto& r : c.runs) {
    const std::string key = r.label + "." + r.case_name;
    t.rows.push_back({r.label, r.case_name, std::string(to_string(r.summary.status)), sig(joint[key]), sig(task[key]),
                      sig(r.summary.metrics.effort.peak_force), sig(r.summary.metrics.effort.chattering, 2)});
  }
  result.tables.push_back(t);
  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s per DOF"));
  result.details["runs"] = comparison_details(c);

  for (const auto& cc : controllers) {
    PlotSpec legs{"leg length errors, legs 1-3, " + cc.label + ", no load (thesis Figs. 4.7-4.8)", "t (s)", "µm", {}};
    const auto file = ctx.dir / ("legs-" + cc.label + "-no_load.csv");
    for (int i = 1; i <= 3; ++i)
      legs.series.push_back({file, "1", "($" + std::to_string(i + 1) + "*1e6)", "leg " + std::to_string(i)});
    ctx.render(result, "legs-" + cc.label + "-no_load.svg", plot_script(legs));
  }
  for (const char* dof : {"x", "y", "z"}) {
    PlotSpec p{std::string("task-space error ") + dof + ", no load (thesis Figs. 4.9-4.10)", "t (s)", "µm", {}};
    for (const auto& cc : controllers)
      p.series.push_back({ctx.dir / c.run(cc.label, "no_load").trace_file, "1",
                          "($" + std::to_string(trace_column(std::string("e_") + dof)) + "*1e6)", cc.label});
    ctx.render(result, std::string("error-") + dof + "-no_load.svg", plot_script(p));
  }
  return result;
}

}  // namespace

StudyDefinition ch4_fuzzy_pid_study() {
  return {
      .name = "ch4-fuzzy-pid",
      .section = "4.3, Figs. 4.7-4.10",
      .title = "Independent-leg PID vs fuzzy-tuned PID",
      .conditions =
          "Scenario `scenarios/thesis/ch4_fuzzy_pid.json`: the helix (4.6)-(4.8) with sptune's C² blends, no "
          "friction, no load and 200 kg, 4 s, ideal measurement, seed 1, **Ts = 10 µs**: with the chapter's gains "
          "(K_P = 8.5e7 N/m, K_D = 9e5 N·s/m, K_I = 100) the sampled PID is unstable at 0.1 ms, and the fuzzy PID, "
          "which raises K_D by up to 50 %, also at 20 µs without load. Controllers: `pid_ch4` (the nominal gains), "
          "`fuzzy_pid` (the tuner of Report B Table 2 with sptune's scales, docs/fuzzy.md) and the same with its "
          "input scales, alpha scale and E/ER breakpoints tuned by the GA "
          "(`scenarios/thesis/ch4_fuzzy_pid_design.json`: both cases, 2.5 s, population 12, 5 generations, "
          "worst-case RMS error and chattering; the knee). Joint errors: max over the legs of |q(X_d) − q(X)| after "
          "0.2 s, from the recorded trace; task errors: max over x, y, z.",
      .figures = {{"joint.pid", "PID joint-space error, no load", "4.3 text, Fig. 4.7", 10.0, "µm", kJoint},
                  {"joint.fuzzy", "fuzzy PID joint-space error, no load", "4.3 text, Fig. 4.8", 5.0, "µm", kJoint},
                  {"task.pid", "PID task-space error bound, no load", "4.3 text, Fig. 4.9", 150.0, "µm", kTask},
                  {"task.fuzzy", "fuzzy PID task-space error bound, no load", "4.3 text, Fig. 4.10", 40.0, "µm",
                   kTask}},
      .claims = {{"fuzzy_better", "4.3 text",
                  "The fuzzy-tuned PID tracks better than the PID with its nominal gains (joint error 10 → 5 µm, "
                  "task error ±150 → ±40 µm).",
                  "The fuzzy-tuned PID is better on every error, but by about a third, not by the half and the "
                  "three quarters the thesis reports. The tuner's input and output scales are sptune's own "
                  "(docs/fuzzy.md), the thesis does not give them: the size of the improvement depends on them.",
                  {{.what = "smaller joint error with no load", .lhs = "joint.fuzzy", .relation = Relation::less,
                    .rhs = "joint.pid", .main = true},
                   {.what = "smaller task error with no load", .lhs = "task.fuzzy", .relation = Relation::less,
                    .rhs = "task.pid", .main = true},
                   {.what = "smaller joint error with 200 kg", .lhs = "joint.fuzzy.loaded", .relation = Relation::less,
                    .rhs = "joint.pid.loaded"},
                   {.what = "smaller task error with 200 kg", .lhs = "task.fuzzy.loaded", .relation = Relation::less,
                    .rhs = "task.pid.loaded"},
                   {.what = "about half the joint error (thesis 10 -> 5 µm): at most 0.6 of the PID's",
                    .lhs = "joint.fuzzy", .relation = Relation::less_equal, .rhs = "joint.pid", .factor = 0.6},
                   {.what = "about a quarter of the task error (thesis 150 -> 40 µm): at most 0.35 of the PID's",
                    .lhs = "task.fuzzy", .relation = Relation::less_equal, .rhs = "task.pid", .factor = 0.35}}},
                 {"similar_forces", "4.3 text",
                  "The fuzzy-tuned PID's control signal is similar to the PID's in smoothness and magnitude.", "",
                  {{.what = "similar magnitude: peak force within a factor 1.5 of the PID's (no more)",
                    .lhs = "peak_force_ratio.fuzzy_over_pid", .relation = Relation::less, .factor = 1.5, .main = true},
                   {.what = "similar magnitude: peak force within a factor 1.5 of the PID's (no less)",
                    .lhs = "peak_force_ratio.fuzzy_over_pid", .relation = Relation::greater, .factor = 1.0 / 1.5,
                    .main = true},
                   {.what = "similar smoothness: chattering within a factor 2 of the PID's (no more)",
                    .lhs = "chattering_ratio.fuzzy_over_pid", .relation = Relation::less, .factor = 2.0, .main = true},
                   {.what = "similar smoothness: chattering within a factor 2 of the PID's (no less)",
                    .lhs = "chattering_ratio.fuzzy_over_pid", .relation = Relation::greater, .factor = 0.5,
                    .main = true}}},
                 {"ga_tuning", "Report B ('tuned manually'); issue of sptune",
                  "A GA tuning of the fuzzy part (scales and membership functions) does at least as well as the "
                  "hand tuning on the same worst-case objectives.",
                  "Not a thesis claim: the thesis tuned its membership functions by hand. The GA here is small "
                  "(its evaluations are counted in the evidence) and its knee trades error against chattering.",
                  ga_at_least_hand_rules("ga_tuning", {"worst RMS error", "worst chattering"})}},
      .run = run,
  };
}

}  // namespace sptune
