// ch6-moga — thesis 6.5.2: the multi-objective GA design of the task-space
// ISMC run as published (population 20, 20 generations, pc 0.8, pm 0.01,
// objectives Σ|s|·Ts and Σ|ṡ|·Ts, Ts = 0.1 ms), its front next to the thesis'
// chosen point (6.59)-(6.62); the same search space re-posed at Ts = 1 ms
// with practical objectives; and the sensitivity of the results to G1 over
// Ts = 1, 0.5, 0.25 ms (docs/simulation.md: G1 acts only through discretisation).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ga/dominance.hpp"
#include "lib/config/csv_field.hpp"
#include "lib/config/json_loader.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/control/switching_margin.hpp"
#include "optim/design_report.hpp"
#include "optim/design_run.hpp"
#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/simulation_batch.hpp"
#include "optim/studies/study_design.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

// The scenario with every case at sample period `ts` and horizon `horizon`.
ScenarioSpec retimed(ScenarioSpec spec, double ts, double horizon) {
  spec.simulation.sample_period = ts;
  spec.simulation.horizon = horizon;
  for (auto& c : spec.cases) {
    c.sample_period.reset();
    c.horizon.reset();
  }
  return spec;
}

struct DesignOutcome {
  std::vector<std::vector<double>> front;  // objective vectors of the feasible first front
  std::vector<double> thesis_point;        // the thesis' gains on the same objectives
  std::vector<double> chosen;              // objectives of the knee
  nlohmann::json chosen_params;
  std::size_t dominating = 0;              // front points that dominate the thesis point
  std::size_t evaluations = 0;
  std::vector<std::string> labels;
  nlohmann::json certificate;              // null unless `reproduce --certify`
};

DesignOutcome run_design_problem(const StudyContext& ctx, StudyResult& result, const std::string& preset,
                                 const std::string& folder, double quick_horizon) {
  const StudyDesign d = run_study_design(ctx, result, preset, folder, {.population = 8, .generations = 2,
                                                                        .horizon = quick_horizon});
  DesignOutcome out;
  out.labels = d.objective_labels;
  out.evaluations = d.evaluations;
  out.front = d.front;
  out.thesis_point = d.hand_objectives;
  out.certificate = d.certificate;
  if (d.found) {
    out.chosen = d.chosen_objectives;
    out.chosen_params = d.chosen.params;
  }
  for (const auto& f : out.front) out.dominating += ga::pareto_dominates(f, out.thesis_point) ? 1 : 0;

  // The front and the thesis' point, in objective space.
  std::ostringstream front, point;
  front.precision(10);
  point.precision(10);
  front << csv_line(out.labels);
  for (const auto& f : out.front) front << f[0] << "," << f[1] << "\n";
  point << csv_line(out.labels) << out.thesis_point[0] << "," << out.thesis_point[1] << "\n";
  ctx.write(result, folder + "/front.csv", front.str());
  ctx.write(result, folder + "/thesis_point.csv", point.str());
  PlotSpec p{folder + ": final first front and the thesis' design (6.59)-(6.62)", out.labels[0], out.labels[1], {}};
  p.points = true;
  p.log_y = true;
  p.series = {{ctx.dir / folder / "front.csv", "1", "2", "sptune front"},
              {ctx.dir / folder / "thesis_point.csv", "1", "2", "thesis (6.59)-(6.62)"}};
  ctx.render(result, folder + "/front.svg", plot_script(p));
  return out;
}

nlohmann::json outcome_json(const DesignOutcome& o) {
  nlohmann::json j = {{"objectives", o.labels},     {"front", o.front},           {"thesis_point", o.thesis_point},
                      {"knee", o.chosen},           {"knee_params", o.chosen_params}, {"front_points_dominating_thesis", o.dominating},
                      {"evaluations", o.evaluations}};
  if (!o.certificate.is_null()) j["fixed_step_certificate"] = o.certificate;
  return j;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const DesignOutcome thesis = run_design_problem(ctx, result, "thesis/design_task_ismc", "thesis-moga", 0.5);
  const DesignOutcome reposed = run_design_problem(ctx, result, "thesis/ch6_moga_reposed", "reposed-1ms", 0.5);
  result.details["thesis_moga"] = outcome_json(thesis);
  result.details["reposed_1ms"] = outcome_json(reposed);

  StudyTable fronts{"The two design problems: size of the final front and where the thesis' design lies",
                    {"problem", "objectives", "front points", "thesis design", "knee of the front",
                     "front points dominating the thesis design"},
                    {}};
  const auto vec = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : ", ") + sig(x);
    return s.empty() ? std::string("—") : s;
  };
  for (const auto* o : {&thesis, &reposed})
    fronts.rows.push_back({o == &thesis ? "as published (Ts = 0.1 ms, no load)" : "re-posed (Ts = 1 ms, both loads)",
                           o->labels[0] + "; " + o->labels[1], std::to_string(o->front.size()), vec(o->thesis_point),
                           vec(o->chosen), std::to_string(o->dominating)});
  result.tables.push_back(fronts);
  // Decided by the claims' comparisons.
  result.measured["thesis_problem.front_points_dominating_thesis_design"] = thesis.dominating;
  result.measured["reposed_problem.front_points_dominating_thesis_design"] = reposed.dominating;
  result.verdicts["thesis_point_optimal"] = {
      "", std::to_string(thesis.dominating) + " of " + std::to_string(thesis.front.size()) +
              " points of sptune's final front (same problem, same GA settings) dominate the thesis' design" +
              (thesis.front.size() == 1 ? "; the two objectives do not conflict here, so the front is a single design"
                                        : "")};
  result.verdicts["reposed_dominates"] = {
      "", std::to_string(reposed.dominating) + " of " + std::to_string(reposed.front.size()) +
              " front points at Ts = 1 ms dominate the thesis' design (worst RMS error " +
              sig(reposed.thesis_point[0] * 1e3) + " mm, chattering " + sig(reposed.thesis_point[1], 2) + " N/s)"};

  // The thesis' error bounds for its design, at its own Ts = 0.1 ms.
  const ScenarioSpec base = thesis_scenario("thesis/ch6_moga_reposed");
  const std::string source = thesis_preset_file("thesis/ch6_moga_reposed");
  const PreparedScenario at_thesis_ts = prepare_scenario(retimed(base, 1e-4, ctx.quick ? 0.5 : 5.0), source);
  const ControllerSpec gains = thesis_controller("task_ismc");
  std::vector<SimulationJob> jobs;
  for (std::size_t k = 0; k < at_thesis_ts.cases.size(); ++k)
    jobs.push_back({.scenario = &at_thesis_ts, .case_index = k, .controller = gains, .seed = case_seed(ctx.seed, k),
                    .intersample_points = ctx.quick ? 0 : 3});  // the thesis' bounds are read off continuous plots
  // G1 sensitivity: the thesis' gains with every G1 = 100, 200, 400 and (6.59), at three sample periods.
  const double kTs[] = {1e-3, 5e-4, 2.5e-4};
  const double kG1[] = {100, 200, 400};
  std::vector<PreparedScenario> retimed_scenarios;
  retimed_scenarios.reserve(3);
  for (double ts : kTs) retimed_scenarios.push_back(prepare_scenario(retimed(base, ts, ctx.quick ? 0.5 : 3.0), source));
  for (std::size_t t = 0; t < 3; ++t)
    for (int g = 0; g < 4; ++g) {
      ControllerSpec c = gains;
      if (g < 3) c.params["g1"] = kG1[g];
      for (std::size_t k = 0; k < 2; ++k)
        jobs.push_back({.scenario = &retimed_scenarios[t], .case_index = k, .controller = c,
                        .seed = case_seed(ctx.seed, k)});
    }
  // Fig. 6.26: the step response the gains were selected by (10 mm in x, as ch5-step), no load and 200 kg.
  const PreparedScenario step = prepared_thesis_scenario("thesis/ch5_step");
  const std::size_t first_step = jobs.size();
  for (std::size_t k = 0; k < step.cases.size(); ++k) {
    SimulationJob j{.scenario = &step, .case_index = k, .controller = gains, .seed = case_seed(ctx.seed, k)};
    if (ctx.quick) j.horizon = 0.25;
    jobs.push_back(std::move(j));
  }
  ctx.say("simulating " + std::to_string(jobs.size()) + " runs (thesis error bounds, G1 sensitivity, step response)");
  const auto out = run_simulations(jobs, ctx.threads);
  result.measured["error.no_load"] = max_translation_error_fine_mm(out[0].summary);
  result.measured["error.loaded"] = max_translation_error_fine_mm(out[1].summary);
  std::string step_evidence;
  for (std::size_t k = 0; k < step.cases.size(); ++k) {
    const auto& m = out[first_step + k].summary.metrics.step;
    const std::string& name = step.cases[k].name;
    const double rise = m && m->rise_time ? *m->rise_time : INFINITY;
    const double overshoot = m ? m->overshoot_percent : INFINITY;
    result.measured["step.rise_time_ms." + name] = rise * 1e3;
    result.measured["step.overshoot_percent." + name] = overshoot;
    step_evidence += std::string(step_evidence.empty() ? "" : "; ") + name + ": rise time (10-90 %) " +
                     (std::isfinite(rise) ? sig(rise * 1e3) + " ms" : std::string("none")) + ", overshoot " +
                     sig(overshoot) + " %, chattering " + sig(out[first_step + k].summary.metrics.effort.chattering, 2) +
                     " N/s";
  }
  result.verdicts["step_response"] = {"", "10 mm step in x, thesis gains (6.59)-(6.62), Ts = 0.1 ms: " + step_evidence};

  StudyTable g1{"G1 sensitivity of the thesis design (K, Kp, Kd, φ of (6.60)-(6.62)), ch5_fast 3 s, worst case over "
                "no load and 200 kg: RMS error (µm) / chattering (N/s)",
                {"Ts (ms)", "G1 = 100", "G1 = 200", "G1 = 400", "G1 of (6.59)", "spread of RMS error (max/min)"},
                {}};
  std::vector<double> spreads;
  nlohmann::json sens = nlohmann::json::array();
  for (std::size_t t = 0; t < 3; ++t) {
    std::vector<std::string> row = {sig(kTs[t] * 1e3)};
    double lo = INFINITY, hi = 0;
    for (int g = 0; g < 4; ++g) {
      const SimSummary& a = out[2 + (t * 4 + static_cast<std::size_t>(g)) * 2].summary;
      const SimSummary& b = out[3 + (t * 4 + static_cast<std::size_t>(g)) * 2].summary;
      double rms = 0;
      for (int i = 0; i < 3; ++i) rms = std::max({rms, a.metrics.rms_error[i], b.metrics.rms_error[i]});
      const double chat = std::max(a.metrics.effort.chattering, b.metrics.effort.chattering);
      const bool ok = a.ok() && b.ok();
      row.push_back(ok ? sig(rms * 1e6) + " / " + sig(chat, 2) : "stopped early");
      lo = std::min(lo, rms);
      hi = std::max(hi, rms);
      sens.push_back({{"ts", kTs[t]}, {"g1", g < 3 ? nlohmann::json(kG1[g]) : nlohmann::json("(6.59)")},
                      {"worst_rms_error", rms}, {"worst_chattering", chat}, {"completed", ok}});
    }
    spreads.push_back(hi / lo);
    row.push_back(sig(hi / lo));
    g1.rows.push_back(row);
  }
  result.tables.push_back(g1);
  result.details["g1_sensitivity"] = sens;
  // Where the thesis' boundary layer puts the sampled switching loop: at the
  // thesis' Ts and at the three above (no delay, the no-load case's plant).
  std::string margins;
  {
    const auto params = load_controller_parameters(gains, JsonPath{"<thesis task_ismc>", ""});
    for (double ts : {1e-4, kTs[0], kTs[1], kTs[2]}) {
      const auto m = switching_margin(*params, at_thesis_ts.cases[0].plant, ts, 0);
      if (!m) continue;
      const std::string key = "switching_loop_gain.ts_" + sig(ts * 1e3) + "ms";
      result.measured[key] = m->loop_gain;
      margins += std::string(margins.empty() ? "" : ", ") + sig(m->loop_gain, 3) + " at " + sig(ts * 1e3) + " ms";
    }
  }
  result.measured["g1_spread.ts_1ms"] = spreads[0];
  result.measured["g1_spread.ts_0.5ms"] = spreads[1];
  result.measured["g1_spread.ts_0.25ms"] = spreads[2];
  result.verdicts["g1_discretisation"] = {
      "", "spread of the worst RMS error over G1 = 100 ... 400: " + sig(spreads[0]) + " at 1 ms, " + sig(spreads[1]) +
              " at 0.5 ms, " + sig(spreads[2]) + " at 0.25 ms; the thesis design's switching loop gain "
              "Ts·K/(φ·m) (stable below 2, no delay): " + margins};
  return result;
}

}  // namespace

StudyDefinition ch6_moga_study() {
  const std::string why_error =
      "sptune measures the true pose at the samples with ideal sensing; the thesis measured through a numerical FK "
      "estimate whose error it mentions. The sub-micrometre errors come with leg-force chattering at the sample "
      "rate: φ = 0.01 puts the sampled switching loop's gain Ts·K/(φ·m) far past its stability limit of 2, at the "
      "thesis' 0.1 ms as at 1 ms (the values are in the evidence of the G1 claim; docs/simulation.md).";
  return {
      .name = "ch6-moga",
      .section = "6.5.2, (6.57)-(6.62), Figs. 6.26-6.40",
      .title = "The thesis' multi-objective GA design of the task-space ISMC, as published and re-posed",
      .conditions =
          "As published: `scenarios/thesis/design_task_ismc.json` — task ISMC, G1 ∈ [100, 400] and K ∈ [5000, "
          "15000] per axis, Kp = 4e4, Kd = 200, φ = 0.01; ch5_fast with no load, Ts = 0.1 ms, 5 s; population 20, "
          "20 generations, pc 0.8, pm 0.01; objectives Σ|s|·Ts and Σ|ṡ|·Ts (max over the six axes; docs/simulation.md: the "
          "exp(−(Σ/w)²) fitness is monotone in the sums). Re-posed: `scenarios/thesis/ch6_moga_reposed.json` — the "
          "same search space at Ts = 1 ms, worst case over no load and 200 kg + friction + 50 N (ch5_fast, 3 s), "
          "objectives worst RMS error (x, y, z) and worst chattering index, population 40, 30 generations. The "
          "thesis' error bounds are checked with its gains (6.59)-(6.62) at Ts = 0.1 ms, 5 s, on both loads "
          "(max over x, y, z of max |e| after 0.2 s, with three points between samples). The G1 sensitivity runs the thesis gains with G1 replaced "
          "at Ts = 1, 0.5, 0.25 ms. The step response of Fig. 6.26 is run with the thesis gains on "
          "`scenarios/thesis/ch5_step.json` (10 mm in x from home, no load and 200 kg, no friction, Ts = 0.1 ms, "
          "0.5 s; the thesis gives no step size).",
      .figures = {{"error.no_load", "task ISMC (6.59)-(6.62), error bound, no load", "6.5.2.2 text", 0.05, "mm",
                   why_error},
                  {"error.loaded", "task ISMC (6.59)-(6.62), error bound, 200 kg + friction", "6.5.2.2 text", 0.1,
                   "mm", why_error}},
      .claims = {{"thesis_point_optimal", "6.5.2.2 text, (6.59)-(6.62)",
                  "(6.59)-(6.62) is one of the Pareto-optimal solutions of the multi-objective GA.",
                  "With G1 acting only through discretisation, Σ|s| and Σ|ṡ| are set mostly by K and the sampled "
                  "switching; rerun with the same settings, the GA finds designs that dominate the published one.",
                  {{.what = "Pareto-optimal: no point of the rerun's final front dominates it",
                    .lhs = "thesis_problem.front_points_dominating_thesis_design", .relation = Relation::less_equal,
                    .factor = 0.0, .main = true}}},
                 {"reposed_dominates", "docs/simulation.md (sptune's re-posed problem)",
                  "Re-posed at Ts = 1 ms with practical objectives, the GA finds designs better than the thesis' on "
                  "both error and chattering.",
                  "No front point dominates the thesis' design in this run.",
                  {{.what = "at least one front point dominates the thesis' design",
                    .lhs = "reposed_problem.front_points_dominating_thesis_design", .relation = Relation::greater,
                    .factor = 0.0, .main = true}}},
                 {"step_response", "Fig. 6.26 caption",
                  "The selected gains meet the step requirement the parameters were chosen by: rise time below "
                  "50 ms with no overshoot.",
                  "Fast, but far from without overshoot. Kd = 200 against Kp = 4e4 (6.62), Kd = √Kp, gives the "
                  "nominal error loop a damping ratio Kd/(2√Kp) = 0.5, 16 % overshoot on its own (6.5.1 asks for "
                  "'a damping factor of 0.7 so that Kd = 2√Kp', itself inconsistent: Kd = 2√Kp is a ratio of 1); "
                  "the switching term with φ = 0.01 chatters about the surface and adds to it, and with 200 kg the "
                  "nominal model misses the payload, so the loop is slower and less damped still.",
                  {{.what = "rise time below 50 ms, no load", .lhs = "step.rise_time_ms.no_load",
                    .relation = Relation::less, .factor = 50.0, .main = true},
                   {.what = "rise time below 50 ms, 200 kg", .lhs = "step.rise_time_ms.loaded_200kg",
                    .relation = Relation::less, .factor = 50.0, .main = true},
                   {.what = "no overshoot (below 1 %), no load", .lhs = "step.overshoot_percent.no_load",
                    .relation = Relation::less, .factor = 1.0, .main = true},
                   {.what = "no overshoot (below 1 %), 200 kg", .lhs = "step.overshoot_percent.loaded_200kg",
                    .relation = Relation::less, .factor = 1.0, .main = true}}},
                 {"g1_discretisation", "docs/simulation.md, (6.57)",
                  "G1 multiplies e − e(0) − ∫ė dt, which is zero in continuous time, so it acts only through "
                  "discretisation: its effect shrinks as Ts decreases.",
                  "The spread does not shrink monotonically over these three sample periods: at 1 ms the thesis' "
                  "boundary layer makes the switching loop unstable and the limit cycle, not G1, sets the error.",
                  {{.what = "the spread over G1 not larger at 0.5 ms than at 1 ms", .lhs = "g1_spread.ts_0.5ms",
                    .relation = Relation::less_equal, .rhs = "g1_spread.ts_1ms"},
                   {.what = "the spread over G1 not larger at 0.25 ms than at 0.5 ms", .lhs = "g1_spread.ts_0.25ms",
                    .relation = Relation::less_equal, .rhs = "g1_spread.ts_0.5ms"}}}},
      .run = run,
  };
}

}  // namespace sptune
