// ch5-hybrid — thesis 5.3.3, Tables 5.2 and 5.3: PID vs the simple
// joint-space SMC vs the new hybrid SMC with the synchronisation surface,
// no load and 200 kg + friction + disturbance; leg forces like Figs.
// 5.29-5.34 and the synchronisation error of the legs over time.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/model/leg_kinematics.hpp"
#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/percent_error_table.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

const std::vector<ComparedController> kControllers = {
    {"pid", "pid_table_5_2", {}},
    {"simple_smc", "joint_smc_simple", {}},
    {"new_smc", "hybrid_sync_smc", {}},
};

const char* kPid =
    "The thesis does not say how it normalises z and the angles (a project decision) and measured the task-space errors "
    "through a numerical FK estimate; x and y, normalised alike, agree.";
const char* kSmcNoLoad =
    "With no load and no friction the nominal-model feed-forward of sptune's hybrid SMC is exact, so only sampling "
    "error remains; the thesis' Table 5.2 SMC rows are also identical to its Table 6.1 rows, which suggests they "
    "were not measured separately.";
const char* kSmcLoaded =
    "x, y and roll agree within 2x; z and yaw are larger in sptune. The thesis gives no boundary layer (sptune's "
    "presets use Ψ = 0.05) and measured through numerical FK; the feed-forward misses the 200 kg payload, which the "
    "K = 1000 N switching term then carries inside its boundary layer.";
const char* kNewSmcLoaded =
    "x agrees within 2x; y, roll and pitch are smaller in sptune, z and yaw larger. Larger: the feed-forward misses "
    "the 200 kg payload, which the switching term and the synchronisation surface then carry inside the boundary "
    "layer (the thesis gives none; sptune's presets use Ψ = 0.05). Smaller: not explained by sptune's model; the "
    "thesis' own row is uneven (Ey 4.5 % against Ex 3.5 % on a trajectory that moves x and y alike, and roll 3 %, "
    "three times its simple SMC's, which its text does not mention), and it measured through numerical FK.";

// Tables 5.2 and 5.3, typed once. The PID yaw of Table 5.2 ("1.2 %" beside
// "yaw is absolute") is ambiguous and left out (-1).
const std::vector<PercentErrorRow> kThesis = {
    {"pid", "no_load", "PID", "Table 5.2", 4.0, 4.0, 0.4, 1.0, 1.0, -1, "", kPid},
    {"simple_smc", "no_load", "simple SMC", "Table 5.2", 0.5, 0.5, 0.05, 0.133, 0.133, 1.2e-3, kSmcNoLoad, kSmcNoLoad},
    {"new_smc", "no_load", "new SMC", "Table 5.2", 0.25, 0.25, 0.05, 0.067, 0.067, 2e-4, kSmcNoLoad, kSmcNoLoad},
    {"pid", "loaded_200kg", "PID", "Table 5.3", 25.0, 25.0, 2.0, 6.0, 6.0, 5e-3, "", kPid},
    {"simple_smc", "loaded_200kg", "simple SMC", "Table 5.3", 5.0, 5.0, 0.267, 1.0, 1.0, 1e-3, kSmcLoaded, kSmcLoaded},
    {"new_smc", "loaded_200kg", "new SMC", "Table 5.3", 3.5, 4.5, 0.133, 3.0, 3.0, 5e-4, kNewSmcLoaded, kNewSmcLoaded},
};

// Synchronisation errors ε_i = c_i e_i − c_{i+1} e_{i+1} (c = 1, leg 6's
// neighbour is leg 1) of the leg errors e = q(X_d) − q(X) along a trace.
std::vector<std::pair<double, Vec6>> sync_errors(const TraceRecorder& trace, const Platform& platform) {
  std::vector<std::pair<double, Vec6>> out;
  for (const auto& row : trace.rows()) {
    const Vec6 e = leg_lengths(platform, row.ref) - leg_lengths(platform, row.pose);
    Vec6 eps;
    for (int i = 0; i < 6; ++i) eps[i] = e[i] - e[(i + 1) % 6];
    out.emplace_back(row.t, eps);
  }
  return out;
}

double rms_between(const std::vector<std::pair<double, Vec6>>& eps, double t0, double t1) {
  double sum = 0;
  long n = 0;
  for (const auto& [t, v] : eps)
    if (t >= t0 && t <= t1) {
      sum += v.squaredNorm() / 6.0;
      ++n;
    }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch6_tables");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, kControllers, {.horizon = ctx.quick ? 1.0 : 0.0});
  measure_percent_errors(kThesis, c, result);

  // Ordering PID > simple SMC > new SMC (max translational percent error), per case.
  const auto trans = [&](const char* label, const char* case_name) {
    const auto& e = c.run(label, case_name).summary.metrics.thesis_error;
    return std::max({e[0], e[1], e[2]});
  };
  // Decided by the claims' comparisons.
  std::string ev;
  double gain[2] = {};
  const char* cases[] = {"no_load", "loaded_200kg"};
  for (int k = 0; k < 2; ++k) {
    const double p = trans("pid", cases[k]), s = trans("simple_smc", cases[k]), n = trans("new_smc", cases[k]);
    result.measured[std::string("max_translation_percent.pid.") + cases[k]] = p;
    result.measured[std::string("max_translation_percent.simple.") + cases[k]] = s;
    result.measured[std::string("max_translation_percent.new.") + cases[k]] = n;
    gain[k] = 1.0 - n / s;
    ev += std::string(k ? "; " : "") + cases[k] + ": PID " + sig(p) + " %, simple SMC " + sig(s) + " %, new SMC " +
          sig(n) + " %";
  }
  result.verdicts["ordering"] = {"", ev};
  result.verdicts["ten_percent"] = {"", "new SMC's max translational error below the simple SMC's by " +
                                            sig(gain[0] * 100) + " % (no load) and " + sig(gain[1] * 100) + " % (200 kg)"};

  // Synchronisation error over time, simple vs new SMC, loaded.
  std::ostringstream csv;
  csv.precision(8);
  csv << "t";
  for (const char* who : {"simple", "new"})
    for (int i = 1; i <= 6; ++i) csv << ",eps" << i << "_" << who;
  csv << "\n";
  const auto es = sync_errors(*c.run("simple_smc", "loaded_200kg").trace, scenario.nominal);
  const auto en = sync_errors(*c.run("new_smc", "loaded_200kg").trace, scenario.nominal);
  for (std::size_t k = 0; k < std::min(es.size(), en.size()); ++k) {
    csv << es[k].first;
    for (int i = 0; i < 6; ++i) csv << "," << es[k].second[i];
    for (int i = 0; i < 6; ++i) csv << "," << en[k].second[i];
    csv << "\n";
  }
  ctx.write(result, "sync-error-loaded_200kg.csv", csv.str());
  // RMS over 0.2-1 s and over the last second of a run.
  const auto windows = [&](const std::vector<std::pair<double, Vec6>>& eps, const char* label, const char* case_name) {
    const double end = c.run(label, case_name).summary.stop_time;
    return std::pair{rms_between(eps, 0.2, 1.0), rms_between(eps, end - 1.0, end)};
  };
  const auto [s_early, s_late] = windows(es, "simple_smc", "loaded_200kg");
  const auto [n_early, n_late] = windows(en, "new_smc", "loaded_200kg");
  // The claim (5.45) is made without friction: the no-load case has none.
  const auto [f_early, f_late] =
      windows(sync_errors(*c.run("new_smc", "no_load").trace, scenario.nominal), "new_smc", "no_load");
  const double sf_late =
      windows(sync_errors(*c.run("simple_smc", "no_load").trace, scenario.nominal), "simple_smc", "no_load").second;
  result.measured["sync_rms_um.simple.no_friction.late"] = sf_late * 1e6;
  result.measured["sync_rms_um.new.no_friction.early"] = f_early * 1e6;
  result.measured["sync_rms_um.new.no_friction.late"] = f_late * 1e6;
  result.measured["sync_rms_um.new.loaded.early"] = n_early * 1e6;
  result.measured["sync_rms_um.new.loaded.late"] = n_late * 1e6;
  result.measured["sync_rms_um.simple.loaded.early"] = s_early * 1e6;
  result.measured["sync_rms_um.simple.loaded.late"] = s_late * 1e6;
  result.verdicts["sync_to_zero"] = {
      "",  // decided by the claim's comparisons
      "RMS synchronisation error, no load and no friction: new SMC " + sig(f_early * 1e6) + " µm (0.2-1 s) → " +
          sig(f_late * 1e6) + " µm (last second), simple SMC " + sig(sf_late * 1e6) + " µm (last second); 200 kg with friction: simple SMC " + sig(s_early * 1e6) + " → " +
          sig(s_late * 1e6) + " µm, new SMC " + sig(n_early * 1e6) + " → " + sig(n_late * 1e6) + " µm"};
  result.details["sync_error_rms"] = {{"simple", {s_early, s_late}}, {"new", {n_early, n_late}}};
  result.tables.push_back(max_error_table(c, "Max tracking error after 0.2 s, the three controllers"));
  result.details["runs"] = comparison_details(c);

  PlotSpec sync{"synchronisation error ε1 = e1 − e2 of the legs, 200 kg + friction", "t (s)", "µm", {}};
  sync.series = {{ctx.dir / "sync-error-loaded_200kg.csv", "1", "($2*1e6)", "simple SMC"},
                 {ctx.dir / "sync-error-loaded_200kg.csv", "1", "($8*1e6)", "new SMC"}};
  ctx.render(result, "sync-error-loaded_200kg.svg", plot_script(sync));
  for (const auto& cc : kControllers) {
    PlotSpec f{"leg forces, " + cc.label + ", 200 kg + friction (thesis Figs. 5.29-5.34)", "t (s)", "kN", {}};
    f.series = leg_force_series(ctx.dir / c.run(cc.label, "loaded_200kg").trace_file);
    ctx.render(result, "forces-" + cc.label + "-loaded_200kg.svg", plot_script(f));
  }
  PlotSpec ex{"tracking error x, 200 kg + friction (thesis Fig. 5.23)", "t (s)", "mm", {}};
  for (const auto& cc : kControllers)
    ex.series.push_back({ctx.dir / c.run(cc.label, "loaded_200kg").trace_file, "1",
                         "($" + std::to_string(trace_column("e_x")) + "*1e3)", cc.label});
  ctx.render(result, "error-x-loaded_200kg.svg", plot_script(ex));
  return result;
}

}  // namespace

StudyDefinition ch5_hybrid_study() {
  return {
      .name = "ch5-hybrid",
      .section = "5.3.3, Tables 5.2 and 5.3, Figs. 5.17-5.34",
      .title = "PID vs simple SMC vs the hybrid SMC with the synchronisation surface",
      .conditions =
          "Scenario `scenarios/thesis/ch6_tables.json` (the conditions of 5.3.3): `ch5_fast`, 5 s, Ts = 0.1 ms, "
          "ideal measurement of the true pose; no load without friction, and 200 kg with friction (5.64) k_v = 50, "
          "k_c = 20, a 50 N uniform leg disturbance and a 20 N backlash dead band (docs/decisions.md), seed 1. Presets: PID `pid_table_5_2` (Kp 1e6, Kd 1e4, "
          "Ki 1e3), simple SMC `joint_smc_simple` (Λ1 = 1000, Λ3 = 0, K = 1000, Ψ = 0.05), new SMC "
          "`hybrid_sync_smc` (Λ1 = 1000, Λ3 = 500, K = 1000, c = 1, μ = 1, Ψ = 0.05). Percent errors as Tables "
          "5.2/5.3 (yaw absolute); pitch, with β ≡ 0, in percent of the roll range. The synchronisation error ε_i = e_i − e_{i+1} is "
          "computed from the leg errors of the trace.",
      .figures = percent_error_figures(kThesis),
      .claims = {{"ordering", "5.3.3 text, Tables 5.2-5.3",
                  "The new SMC tracks better than the simple SMC, which tracks better than PID.",
                  "With 200 kg the thesis' order holds. With no load both SMCs track to micrometres (their shared "
                  "feed-forward is exact), and the new SMC's extra Λ3 term makes it slightly worse.",
                  {{.what = "simple SMC below PID, no load", .lhs = "max_translation_percent.simple.no_load",
                    .relation = Relation::less, .rhs = "max_translation_percent.pid.no_load"},
                   {.what = "new SMC below simple SMC, no load", .lhs = "max_translation_percent.new.no_load",
                    .relation = Relation::less, .rhs = "max_translation_percent.simple.no_load"},
                   {.what = "simple SMC below PID, 200 kg", .lhs = "max_translation_percent.simple.loaded_200kg",
                    .relation = Relation::less, .rhs = "max_translation_percent.pid.loaded_200kg"},
                   {.what = "new SMC below simple SMC, 200 kg", .lhs = "max_translation_percent.new.loaded_200kg",
                    .relation = Relation::less, .rhs = "max_translation_percent.simple.loaded_200kg"}}},
                 {"ten_percent", "5.3.3 text",
                  "In both cases the new sliding mode controller is more than 10 % better in tracking error.",
                  "True with 200 kg; with no load both errors are micrometres and the simple SMC's is the smaller.",
                  {{.what = "more than 10 % better with no load: at most 0.9 of the simple SMC's error",
                    .lhs = "max_translation_percent.new.no_load", .relation = Relation::less,
                    .rhs = "max_translation_percent.simple.no_load", .factor = 0.9},
                   {.what = "more than 10 % better with 200 kg: at most 0.9 of the simple SMC's error",
                    .lhs = "max_translation_percent.new.loaded_200kg", .relation = Relation::less,
                    .rhs = "max_translation_percent.simple.loaded_200kg", .factor = 0.9}}},
                 {"sync_to_zero", "5.3.1 text, (5.43)",
                  "The new sliding surface drives the synchronisation error to zero.",
                  "The claim is made without friction ((5.45) shows the friction term that would otherwise remain), "
                  "so it is judged on the no-load case, which has none; with friction and 200 kg the new surface is "
                  "only required to beat the simple SMC; there both grow over the run (the thesis too calls them only "
                  "bounded), the new SMC's from about 97 to 349 µm RMS. Without friction the error does go to "
                  "zero, but the simple SMC, with the same exact feed-forward, takes it lower still: the zero is the "
                  "feed-forward's, not the synchronisation surface's. With c = 1, μ = 1 the surface is mostly a "
                  "steeper Λ1 (docs/simulation.md).",
                  {{.what = "without friction the new SMC's synchronisation error is driven to zero: below 0.1 µm "
                            "RMS in the last second",
                    .lhs = "sync_rms_um.new.no_friction.late", .relation = Relation::less, .factor = 0.1, .main = true},
                   {.what = "without friction it falls: the last second's RMS below that of 0.2-1 s",
                    .lhs = "sync_rms_um.new.no_friction.late", .relation = Relation::less,
                    .rhs = "sync_rms_um.new.no_friction.early"},
                   {.what = "without friction, and owed to the synchronisation surface: below the simple SMC's "
                            "in the last second",
                    .lhs = "sync_rms_um.new.no_friction.late", .relation = Relation::less,
                    .rhs = "sync_rms_um.simple.no_friction.late"},
                   {.what = "with friction and 200 kg, smaller than the simple SMC's early on",
                    .lhs = "sync_rms_um.new.loaded.early", .relation = Relation::less,
                    .rhs = "sync_rms_um.simple.loaded.early"},
                   {.what = "with friction and 200 kg, smaller than the simple SMC's in the last second",
                    .lhs = "sync_rms_um.new.loaded.late", .relation = Relation::less,
                    .rhs = "sync_rms_um.simple.loaded.late"}}}},
      .run = run,
  };
}

}  // namespace sptune
