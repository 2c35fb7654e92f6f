// ch5-step — thesis Table 5.1 and Fig. 5.5: step responses in x of the
// task-space SMC for Λ = 200, 250, 300 with K of (5.22), no load and 200 kg:
// overshoot, steady-state error, settling time, and whether the chattering
// the thesis reports for the largest Λ is sustained.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/config/json_saver.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/simulation_batch.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

constexpr double kLambdas[] = {200, 250, 300};
const char* kCases[] = {"no_load", "loaded_200kg"};

// Table 5.1, typed once: overshoot %, ess, settling time (s).
struct Row {
  double overshoot, ess, settling;
};
constexpr Row kTable[2][3] = {{{0.166, 1.61e-3, 0.124}, {0.114, 1.14e-3, 0.104}, {0.1026, 1.3e-3, 0.118}},
                              {{0.1683, 1.4e-3, 0.122}, {0.158, 1.37e-3, 0.11}, {0.1532, 1.32e-3, 0.124}}};

std::string id(const char* what, int c, int l) {
  return std::string(what) + "." + kCases[c] + ".lambda" + std::to_string(static_cast<int>(kLambdas[l]));
}

// Overshoot and settling time do not grow from one Λ to the next, per case.
// A settling time that was not measured fails its comparison.
std::vector<ClaimComparison> lambda_trend_rules() {
  std::vector<ClaimComparison> rules;
  for (int c = 0; c < 2; ++c)
    for (int l = 1; l < 3; ++l)
      for (const char* what : {"overshoot", "settling"}) {
        const std::string from = std::to_string(static_cast<int>(kLambdas[l - 1])),
                          to = std::to_string(static_cast<int>(kLambdas[l]));
        rules.push_back({.what = std::string(what) + " not larger at Λ = " + to + " than at " + from + ", " + kCases[c],
                         .lhs = id(what, c, l), .relation = Relation::less_equal, .rhs = id(what, c, l - 1)});
      }
  return rules;
}

const char* kOvershoot =
    "The thesis ran the fuzzy SMC (5.9) in Simulink; sptune samples it at 0.1 ms with K of (5.22) and the input "
    "scale s_scale = 0.05 (not given by the thesis). With 200 kg the overshoot falls with Λ as in the thesis and is "
    "1.3-1.7 times larger. With no load the switching loop is unstable about s = 0 (loop gain "
    "Ts·K·f'(0)/(s_scale·m) > 2, docs/fuzzy.md): the leg forces chatter at the sample rate (see the chattering "
    "columns), the response stays below the step by the offset that chatter leaves (2-8 % of it, see ess), and the "
    "overshoot is 0.";
const char* kEss =
    "The thesis gives neither the unit of ess nor the step size; sptune reports the mean |e| over the last 0.1 s "
    "divided by the 10 mm step. With no load that is the offset below the step that the sustained chatter leaves "
    "(see the overshoot rows). With 200 kg the response comes to rest just past the step and stays there, so ess "
    "equals the overshoot: what the overshoot column shows there is a steady offset, not a transient.";
const char* kSettling =
    "With no load the chatter keeps the error outside the 2 % band to the end, so no settling time exists; with "
    "200 kg the error settles on the surface s = Λe + ė in about ln(50)/Λ (14-20 ms), faster than the thesis' "
    "0.1-0.12 s.";

std::vector<ThesisFigure> figures() {
  std::vector<ThesisFigure> out;
  for (int c = 0; c < 2; ++c)
    for (int l = 0; l < 3; ++l) {
      const std::string who =
          std::string(c ? "200 kg" : "no load") + ", Λ = " + std::to_string(static_cast<int>(kLambdas[l]));
      out.push_back({id("overshoot", c, l), "overshoot, " + who, "Table 5.1", kTable[c][l].overshoot, "%", kOvershoot});
      out.push_back({id("ess", c, l), "steady-state error, " + who, "Table 5.1", kTable[c][l].ess, "", kEss});
      out.push_back({id("settling", c, l), "settling time (2 %), " + who, "Table 5.1", kTable[c][l].settling, "s",
                     kSettling});
    }
  return out;
}

// Total variation of the leg forces per second over [t0, t1] of a trace.
double chattering_between(const TraceRecorder& trace, double t0, double t1) {
  double tv = 0.0, first = -1, last = 0;
  const auto& rows = trace.rows();
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k - 1].t < t0 || rows[k].t > t1) continue;
    tv += (rows[k].forces - rows[k - 1].forces).cwiseAbs().sum();
    if (first < 0) first = rows[k - 1].t;
    last = rows[k].t;
  }
  return last > first ? tv / (last - first) : 0.0;
}

// What the figures need of a trace, every sample: t, e_x and the leg forces.
std::string step_csv(const TraceRecorder& trace) {
  std::ostringstream o;
  o.precision(8);
  o << "t,e_x,f1,f2,f3,f4,f5,f6\n";
  for (const auto& r : trace.rows()) {
    o << r.t << ',' << r.ref[0] - r.pose[0];
    for (int i = 0; i < 6; ++i) o << ',' << r.forces[i];
    o << '\n';
  }
  return o.str();
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch5_step");
  std::vector<SimulationJob> jobs;
  for (int c = 0; c < 2; ++c)
    for (double lambda : kLambdas) {
      ControllerSpec smc = thesis_controller("task_fsmc");
      smc.params["lambda"] = lambda;
      SimulationJob j{.scenario = &scenario, .case_index = static_cast<std::size_t>(c), .controller = smc,
                      .seed = case_seed(ctx.seed, static_cast<std::size_t>(c))};
      j.trace = TraceOptions{};  // every sample: the chattering window needs them
      if (ctx.quick) j.horizon = 0.25;
      jobs.push_back(std::move(j));
    }
  ctx.say("simulating " + std::to_string(jobs.size()) + " step responses");
  const auto out = run_simulations(jobs, ctx.threads);

  StudyTable table{"Step responses of the task-space fuzzy SMC in x (10 mm step, K of (5.22), s_scale = 0.05)",
                   {"case", "Λ", "status", "overshoot (%)", "rise time (ms)", "settling time (ms)",
                    "ess / step", "chattering, first 0.1 s (N/s)", "chattering, last 0.1 s (N/s)"},
                   {}};
  nlohmann::json runs = nlohmann::json::array();
  double late_ratio[2][3] = {};
  for (int c = 0; c < 2; ++c)
    for (int l = 0; l < 3; ++l) {
      const SimulationOutcome& o = out[static_cast<std::size_t>(c * 3 + l)];
      const auto& step = o.summary.metrics.step;
      const double horizon = o.summary.stop_time;
      const double early = chattering_between(*o.trace, 0.0, 0.1);
      const double late = chattering_between(*o.trace, horizon - 0.1, horizon);
      late_ratio[c][l] = early > 0 ? late / early : 0.0;
      if (step) {
        result.measured[id("overshoot", c, l)] = step->overshoot_percent;
        result.measured[id("ess", c, l)] = step->steady_state_error / 0.01;
        if (step->settling_time) result.measured[id("settling", c, l)] = *step->settling_time;
      }
      const auto ms = [](const std::optional<double>& v) { return v ? sig(*v * 1e3) : std::string("—"); };
      table.rows.push_back({kCases[c], sig(kLambdas[l]), std::string(to_string(o.summary.status)),
                            step ? sig(step->overshoot_percent) : "—", step ? ms(step->rise_time) : "—",
                            step ? ms(step->settling_time) : "—", step ? sig(step->steady_state_error / 0.01) : "—",
                            sig(early, 2), sig(late, 2)});
      const std::string file = "trace-" + std::string(kCases[c]) + "-lambda" +
                               std::to_string(static_cast<int>(kLambdas[l])) + ".csv";
      ctx.write(result, file, step_csv(*o.trace));
      runs.push_back({{"case", kCases[c]}, {"lambda", kLambdas[l]},
                      {"status", std::string(to_string(o.summary.status))},
                      {"chattering_first_0.1s", early}, {"chattering_last_0.1s", late},
                      {"metrics", save_value(o.summary.metrics)}});
    }
  result.tables.push_back(table);
  result.details["runs"] = runs;

  // Claims of 5.1.4.1.
  const auto get = [&](const char* what, int c, int l) {
    const auto it = result.measured.find(id(what, c, l));
    return it == result.measured.end() ? std::nan("") : it->second;
  };
  // Per case: both overshoot and settling time fall as Λ grows (decided by
  // the claim's comparisons).
  std::string ev;
  for (int c = 0; c < 2; ++c) {
    const auto ms = [&](int l) {
      const double v = get("settling", c, l);
      return std::isfinite(v) ? sig(v * 1e3) : std::string("none");
    };
    ev += std::string(c ? "; 200 kg" : "no load") + ": overshoot " + sig(get("overshoot", c, 0)) + " → " +
          sig(get("overshoot", c, 1)) + " → " + sig(get("overshoot", c, 2)) + " %, settling " + ms(0) + " → " + ms(1) +
          " → " + ms(2) + " ms";
  }
  result.verdicts["lambda_trend"] = {"", ev};
  for (int c = 0; c < 2; ++c) result.measured[std::string("chatter_late_over_early.") + kCases[c] + ".lambda300"] = late_ratio[c][2];
  result.verdicts["chatter_lambda3"] = {
      "", "Λ = 300, chattering of the last 0.1 s / first 0.1 s: no load " + sig(late_ratio[0][2], 2) + ", 200 kg " +
              sig(late_ratio[1][2], 2) + " (sustained when > 0.1)"};
  const auto& s200 = out[0].summary.metrics.step;
  if (s200 && s200->rise_time) result.measured["rise_time.no_load.lambda200"] = *s200->rise_time;
  result.measured["chatter_late_over_early.no_load.lambda200"] = late_ratio[0][0];
  result.verdicts["rise_time"] = {"",  // decided by the claim's comparisons
                                  s200 && s200->rise_time ? "Λ = 200, no load: rise time " +
                                                                sig(*s200->rise_time * 1e3) + " ms, overshoot " +
                                                                sig(s200->overshoot_percent) + " %"
                                                          : "no rise time measured"};

  PlotSpec fig{"step response error e_x, 10 mm step in x (thesis Fig. 5.5)", "t (s)", "e_x (mm)", {}};
  for (int c = 0; c < 2; ++c)
    for (int l = 0; l < 3; ++l)
      fig.series.push_back({ctx.dir / ("trace-" + std::string(kCases[c]) + "-lambda" +
                                       std::to_string(static_cast<int>(kLambdas[l])) + ".csv"),
                            "1", "($2*1e3)",
                            std::string(kCases[c]) + ", Λ = " + sig(kLambdas[l])});
  ctx.render(result, "step-error-x.svg", plot_script(fig));
  PlotSpec forces{"leg force f2 during the step, Λ = 300 (the chattering of 5.1.4.1)", "t (s)", "f2 (kN)", {}};
  for (int c = 0; c < 2; ++c)
    forces.series.push_back({ctx.dir / ("trace-" + std::string(kCases[c]) + "-lambda300.csv"), "1",
                             "($4*1e-3)", kCases[c]});
  ctx.render(result, "step-force-lambda300.svg", plot_script(forces));
  return result;
}

}  // namespace

StudyDefinition ch5_step_study() {
  return {
      .name = "ch5-step",
      .section = "5.1.4.1, Table 5.1, Fig. 5.5",
      .title = "Step responses of the task-space SMC for three surface slopes",
      .conditions =
          "Scenario `scenarios/thesis/ch5_step.json`: a 10 mm step in x from the home pose at t = 0 (the thesis "
          "gives no size), 0.5 s, Ts = 0.1 ms, no friction or disturbance, no load and 200 kg (uniform disc). "
          "Controller `task_fsmc` (5.7)-(5.9), (5.19)-(5.22): Λ = 200, 250, 300, K = 3e5·diag(1, 0.03, 1, 0.03, "
          "0.03, 0.03), the 7-term fuzzy switching of 5.1.3 on s / s_scale with s_scale = 0.05 (sptune's choice, "
          "the boundary layer of `task_smc`). Overshoot in % of the step, settling "
          "time in the 2 % band, steady-state error = mean |e| over the last 0.1 s / step size. Chattering is the "
          "total variation of the six leg forces per second, over the first and the last 0.1 s.",
      .figures = figures(),
      .claims = {{"lambda_trend", "5.1.4.1 text",
                  "As Λ increases, overshoot and settling time decrease.",
                  "It holds with 200 kg, although the switching chatters there too (next claim): the heavier "
                  "platform moves little under the chattering force, so the step's own response shows. With no "
                  "load the chatter of the sampled switching loop, unstable about s = 0, dominates: the response "
                  "does not stay in the 2 % band at the larger Λ.",
                  lambda_trend_rules()},
                 {"chatter_lambda3", "5.1.4.1 text",
                  "For Λ3 = 300 the chattering in the control signal is sustained with no load but vanishes after "
                  "some time with 200 kg.",
                  "Sampled at 0.1 ms with K of (5.22) and s_scale = 0.05, the switching loop's gain "
                  "Ts·K·f'(0)/(s_scale·m) is above "
                  "the discrete stability limit with and without the load (docs/simulation.md), so the chatter is "
                  "sustained in both cases, and the contrast the claim is about does not appear; a larger s_scale "
                  "would change that.",
                  {{.what = "sustained with no load: last 0.1 s above a tenth of the first",
                    .lhs = "chatter_late_over_early.no_load.lambda300", .relation = Relation::greater, .factor = 0.1},
                   {.what = "vanishes with 200 kg: last 0.1 s below a tenth of the first",
                    .lhs = "chatter_late_over_early.loaded_200kg.lambda300", .relation = Relation::less,
                    .factor = 0.1, .main = true}}},
                 {"rise_time", "Fig. 5.5 caption and text",
                  "Λ = 200 gives a rise time below 50 ms with no overshoot.",
                  "It rises fast without overshoot, but the unloaded loop chatters on (the sampled switching loop is "
                  "unstable about s = 0, see above) and holds short of the step: not the clean response of Fig. 5.5.",
                  {{.what = "rise time below 50 ms (Λ = 200, no load)", .lhs = "rise_time.no_load.lambda200",
                    .relation = Relation::less, .factor = 0.05, .main = true},
                   {.what = "no overshoot: below 1 %", .lhs = "overshoot.no_load.lambda200", .relation = Relation::less,
                    .factor = 1.0},
                   {.what = "it reaches the step: steady-state error below 1 % of it", .lhs = "ess.no_load.lambda200",
                    .relation = Relation::less, .factor = 0.01},
                   {.what = "the chattering dies out: last 0.1 s below a tenth of the first",
                    .lhs = "chatter_late_over_early.no_load.lambda200", .relation = Relation::less, .factor = 0.1}}}},
      .run = run,
  };
}

}  // namespace sptune
