// ch5-controllers — thesis Figs. 5.6-5.8 (5.1.4.2): the task-space fuzzy SMC
// (5.9), as the thesis ran it, and the crisp task-space SMC, against a
// joint-space SMC and the GA-tuned PID, no load and 200 kg, on the trajectory
// of 5.1.4 and on the fast trajectory of 5.3.3.
#include <algorithm>

#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

const std::vector<ComparedController> kControllers = {
    {"tfsmc", "task_fsmc", {}},
    {"tsmc", "task_smc", {}},
    {"jsmc", "joint_smc_ch5_task_gains", {}},
    {"jsmc_k1000", "joint_smc_ch5", {}},
    {"pid_ga", "pid_ga", {}},
};
const char* kCases[] = {"circle_no_load", "circle_loaded_200kg", "fast_no_load", "fast_loaded_200kg"};

const char* kTsmc =
    "K of (5.22) with s_scale = 0.05 makes the sampled switching loop unstable about s = 0 (the fuzzy switching's "
    "slope there acts like a boundary layer of that width, Ts·K/(s_scale·m) > 2): the leg forces chatter at the "
    "sample rate with peaks near 1e6 N, and the x and z errors settle to an offset that the chattering term leaves "
    "(its average is not the force the tracking needs), larger with no load (the lighter platform has the larger "
    "loop gain) than with 200 kg, where sptune's error is below the thesis' bound. The crisp boundary-layer SMC "
    "(`task_smc`, Ψ = 0.05) beside it in the table behaves alike. The thesis ran the fuzzy SMC in Simulink and read "
    "the bound off its figures.";
const char* kJsmc =
    "The thesis gives its joint-space SMC only as 'gains and slope the same as the task-space one': sptune takes Λ1 = "
    "200 and the diagonal of (5.22) leg by leg, which with Ψ = 0.05 chatters at the sample rate (peak forces near "
    "3e5 N), as the TSMC does.";
const char* kPid = "";

// TSMC < JSMC < PID in each case, for the fuzzy SMC (5.9) the thesis ran and
// for the crisp boundary-layer SMC beside it.
std::vector<ClaimComparison> ordering_rules() {
  std::vector<ClaimComparison> rules;
  for (const char* k : kCases) {
    const std::string c = k;
    rules.push_back({.what = "fuzzy TSMC (5.9) below JSMC, " + c, .lhs = "tfsmc." + c, .relation = Relation::less,
                     .rhs = "jsmc." + c});
    rules.push_back({.what = "crisp TSMC below JSMC, " + c, .lhs = "tsmc." + c, .relation = Relation::less, .rhs = "jsmc." + c});
    rules.push_back({.what = "JSMC below PID, " + c, .lhs = "jsmc." + c, .relation = Relation::less, .rhs = "pid." + c});
  }
  return rules;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch5_controllers");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, kControllers, {.horizon = ctx.quick ? 1.0 : 0.0});
  result.measured["pid.no_load"] = max_translation_error_mm(c.run("pid_ga", "circle_no_load").summary);
  result.measured["jsmc.no_load"] = max_translation_error_mm(c.run("jsmc", "circle_no_load").summary);
  result.measured["tfsmc.no_load"] = max_translation_error_mm(c.run("tfsmc", "circle_no_load").summary);
  result.measured["tfsmc.loaded"] = max_translation_error_mm(c.run("tfsmc", "circle_loaded_200kg").summary);

  // The ordering TSMC < JSMC < PID, per case (decided by the claim's comparisons).
  std::string ev;
  for (const char* k : kCases) {
    const double f = max_translation_error_mm(c.run("tfsmc", k).summary),
                 t = max_translation_error_mm(c.run("tsmc", k).summary), j = max_translation_error_mm(c.run("jsmc", k).summary),
                 p = max_translation_error_mm(c.run("pid_ga", k).summary);
    result.measured[std::string("tfsmc.") + k] = f;
    result.measured[std::string("tsmc.") + k] = t;
    result.measured[std::string("jsmc.") + k] = j;
    result.measured[std::string("pid.") + k] = p;
    ev += std::string(ev.empty() ? "" : "; ") + k + ": fuzzy TSMC " + sig(f) + ", crisp TSMC " + sig(t) + ", JSMC " +
          sig(j) + ", PID " + sig(p) + " mm";
  }
  result.verdicts["ordering"] = {"", ev};
  // Fig. 5.8: smooth, not excessive leg forces of the TSMC. "Smooth" here: the
  // forces' total variation per second is below 100 times their peak (no
  // full-amplitude swing faster than about 16 Hz).
  // Of the fuzzy SMC (5.9), the law of the thesis' figure.
  const auto& f = c.run("tfsmc", "circle_no_load").summary.metrics.effort;
  const auto& fp = c.run("pid_ga", "circle_no_load").summary.metrics.effort;
  const double ratio = chattering_per_peak(f);
  result.measured["tfsmc.chattering_per_peak"] = ratio;
  result.measured["tfsmc.peak_force_over_pid"] = f.peak_force / std::max(fp.peak_force, 1e-9);
  result.verdicts["smooth_forces"] = {
      "", "fuzzy TSMC, circle no load: peak |f| " + sig(f.peak_force) + " N, chattering " + sig(f.chattering, 2) +
              " N/s (" + sig(ratio, 2) + " per second of the peak; PID: peak " + sig(fp.peak_force) +
              " N, chattering " + sig(fp.chattering, 2) + " N/s)"};

  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s, all runs"));
  result.details["runs"] = comparison_details(c);

  // Figures in the style of 5.6a-f (no load, each DOF), 5.7a-b (200 kg, x and y) and 5.8 (TSMC leg forces).
  const char* dofs[] = {"x", "y", "z", "alpha", "beta", "gamma"};
  const auto series = [&](const char* case_name, const std::string& column, const std::string& scale) {
    std::vector<PlotSeries> s;
    for (const auto& cc : kControllers)
      s.push_back({ctx.dir / c.run(cc.label, case_name).trace_file, "1",
                   "($" + std::to_string(trace_column(column)) + scale + ")", cc.label});
    return s;
  };
  for (int i = 0; i < 6; ++i) {
    const bool angle = i >= 3;
    PlotSpec p{std::string("tracking error ") + dofs[i] + ", no load, 5.1.4 trajectory (thesis Fig. 5.6" +
                   static_cast<char>('a' + i) + ")",
               "t (s)", angle ? "mrad" : "mm", series("circle_no_load", std::string("e_") + dofs[i], "*1e3")};
    ctx.render(result, std::string("error-") + dofs[i] + "-no_load.svg", plot_script(p));
  }
  for (int i = 0; i < 2; ++i) {
    PlotSpec p{std::string("tracking error ") + dofs[i] + ", 200 kg (thesis Fig. 5.7" + static_cast<char>('a' + i) +
                   ")",
               "t (s)", "mm", series("circle_loaded_200kg", std::string("e_") + dofs[i], "*1e3")};
    ctx.render(result, std::string("error-") + dofs[i] + "-loaded.svg", plot_script(p));
  }
  PlotSpec forces{"fuzzy TSMC leg forces, no load (thesis Fig. 5.8)", "t (s)", "kN", {}};
  forces.series = leg_force_series(ctx.dir / c.run("tfsmc", "circle_no_load").trace_file);
  ctx.render(result, "forces-tfsmc-no_load.svg", plot_script(forces));
  return result;
}

}  // namespace

StudyDefinition ch5_controllers_study() {
  return {
      .name = "ch5-controllers",
      .section = "5.1.4.2, Figs. 5.6-5.8",
      .title = "Task-space SMC vs joint-space SMC vs GA-tuned PID",
      .conditions =
          "Scenario `scenarios/thesis/ch5_controllers.json`, 5 s, Ts = 0.1 ms, ideal measurement, seed 1. The "
          "figures of 5.1.4 use the first (5.16) (`ch5_circle`, β0 = γ0 = 10°, no friction): the thesis figures are "
          "compared on it. The same controllers also run on `ch5_fast` (5.3.3; 200 kg with friction and a 50 N "
          "disturbance). Controllers: `task_fsmc` (the fuzzy SMC (5.9) the thesis' figures show: Λ = 200, K of (5.22), "
          "the 7-term switching of 5.1.3 on s / 0.05), `task_smc` (the same with a crisp boundary layer Ψ = 0.05), "
          "the joint-space SMC `jsmc` = `joint_smc_ch5_task_gains` (hybrid SMC with Λ3 = 0: s = Λ1 e + ė on leg "
          "lengths, nominal-model feed-forward from the reference, Ψ = 0.05; 'gains and slope the same as the "
          "task-space one': Λ1 = 200 and the diagonal of (5.22) taken leg by leg, K = [3e5, 9e3, 3e5, 9e3, 9e3, 9e3] "
          "N), beside it `jsmc_k1000` = `joint_smc_ch5` (the same with K = 1000 N per leg, a switching gain that "
          "does not chatter; not the thesis') and `pid_ga` ((5.23)-(5.24)). Errors: max over x, y, z of max |e| after "
          "0.2 s.",
      .figures = {{"pid.no_load", "PID error bound, no load", "5.1.4.2 text, Fig. 5.6", 15.0, "mm", kPid},
                  {"jsmc.no_load", "joint-space SMC error bound, no load", "5.1.4.2 text, Fig. 5.6", 5.0, "mm", kJsmc},
                  {"tfsmc.no_load", "fuzzy TSMC (5.9) error bound, no load", "5.1.4.2 text, Fig. 5.6", 0.1, "mm", kTsmc},
                  {"tfsmc.loaded", "fuzzy TSMC (5.9) error bound, 200 kg", "5.1.4.2 text, Fig. 5.7", 1.0, "mm", kTsmc}},
      .claims = {{"ordering", "5.1.4.2 text, Figs. 5.6-5.7",
                  "The TSMC tracks better than the joint-space SMC, which tracks better than PID.",
                  "The order holds on the trajectory of 5.1.4 with and without load, and on ch5_fast with 200 kg. On "
                  "ch5_fast without load the joint-space SMC with the thesis' gains is as good as the fuzzy TSMC and "
                  "better than the crisp one: all three chatter at the sample rate, and the error each leaves is "
                  "set by the chattering, not by the surface. A joint-space SMC with a small switching gain "
                  "(`jsmc_k1000` in the table, not the thesis') beats both TSMCs without load.",
                  ordering_rules()},
                 {"smooth_forces", "5.1.4.2 text, Fig. 5.8",
                  "The TSMC's leg forces are not excessive and are smooth, without chattering.",
                  "Judged on the fuzzy SMC (5.9), the law of Fig. 5.8. With K of (5.22) (3e5 on x and z) and "
                  "s_scale = 0.05, the sampled switching loop has a loop gain Ts·K/(s_scale·m) above the discrete "
                  "stability limit, so the forces chatter at the sample rate (docs/simulation.md); the thesis' "
                  "fuzzy switching in Simulink does not show it.",
                  {{.what = "smooth: the forces' variation per second below 100 times their peak (circle, no load)",
                    .lhs = "tfsmc.chattering_per_peak", .relation = Relation::less, .factor = kSmoothChatteringPerPeak,
                    .main = true},
                   {.what = "not excessive: peak force at most twice the PID's", .lhs = "tfsmc.peak_force_over_pid",
                    .relation = Relation::less_equal, .factor = 2.0}}}},
      .run = run,
  };
}

}  // namespace sptune
