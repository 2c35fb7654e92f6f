// ch7-nfsmc — thesis 7.6, Figs. 7.6-7.8: the classical SMC (7.31), the fuzzy
// SMC and the neuro-fuzzy SMC (7.4) on the pendulum benchmark (7.27)-(7.30);
// the same fuzzy system made ten times steeper, where the sampled FSMC
// chatters; and the NFSMC on the platform (conclusion 9) beside the
// task-space ISMC on ch5_fast with 200 kg + friction + 50 N.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/config/embedded_documents.hpp"
#include "lib/siso/pendulum_simulation.hpp"
#include "optim/studies/controller_comparison.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

using siso::PendulumLaw;

constexpr const char* kSwitchingFile = "scenarios/thesis/controllers/ch7_fsmc_switching.fis";
constexpr double kSteepScale = 0.01;  // ten times steeper than the preset's s_scale = 0.1
constexpr int kDecimation = 5;        // odd, so that a period-2 chatter shows in the traces
constexpr double kZoomFrom = 5.0, kZoomTo = 5.2;

struct PendulumCase {
  std::string label;
  PendulumLaw law;
  double s_scale;
  siso::PendulumRun run;
  double settle = 0.0;  // |e| < 10 mrad from here on, s
};

std::shared_ptr<const FuzzySystem> ch7_switching() {
  const auto text = embedded_document(kSwitchingFile);
  if (!text) throw std::runtime_error(std::string("ch7-nfsmc: ") + kSwitchingFile + " is not compiled in");
  return std::make_shared<const FuzzySystem>(
      FuzzySystem::parse(*text, FuzzyFormat::fis, std::string("<embedded ") + kSwitchingFile + ">"));
}

std::string trace_csv(const siso::PendulumTrace& tr, double from, double to, int decimation) {
  std::string out = "t,x1,x2,x_d,e,s,u,u_f,u_nn\n";
  char line[320];
  for (std::size_t k = 0; k < tr.t.size(); k += static_cast<std::size_t>(decimation)) {
    if (tr.t[k] < from - 1e-12 || tr.t[k] > to + 1e-12) continue;
    std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", tr.t[k], tr.x1[k], tr.x2[k],
                  tr.xd[k], tr.e[k], tr.s[k], tr.u[k], tr.u_f[k], tr.u_nn[k]);
    out += line;
  }
  return out;
}

// The time after which |e| stays below `level` (the horizon if never).
double settling_time(const siso::PendulumTrace& tr, double level) {
  double t = 0.0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (std::abs(tr.e[k]) >= level) t = k + 1 < tr.t.size() ? tr.t[k + 1] : tr.t[k];
  return t;
}

PlotSpec pendulum_plot(const StudyContext& ctx, const std::string& title, const std::string& ylabel,
                       const std::vector<const PendulumCase*>& cases, const std::string& column,
                       const std::string& suffix = "") {
  PlotSpec p{title, "t (s)", ylabel, {}};
  for (const PendulumCase* c : cases)
    p.series.push_back({ctx.dir / ("pendulum-" + c->label + suffix + ".csv"), "1", column, c->label});
  return p;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const auto switching = ch7_switching();
  siso::PendulumSimOptions o;
  o.record = true;
  std::vector<PendulumCase> cases = {{"smc", PendulumLaw::smc, 0.1, {}, 0.0},
                                     {"fsmc", PendulumLaw::fsmc, 0.1, {}, 0.0},
                                     {"nfsmc", PendulumLaw::nfsmc, 0.1, {}, 0.0},
                                     {"fsmc_steep", PendulumLaw::fsmc, kSteepScale, {}, 0.0},
                                     {"nfsmc_steep", PendulumLaw::nfsmc, kSteepScale, {}, 0.0}};
  ctx.say("pendulum benchmark: SMC, FSMC, NFSMC");
  StudyTable table{"Pendulum benchmark (7.27)-(7.30), Ts = 1 ms, 10 s",
                   {"controller", "s_scale", "ISE (rad²·s)", "max |e|, t ≥ 1 s (mrad)", "RMS e, t ≥ 1 s (mrad)",
                    "TV(u)", "chattering, last 1 s (1/s)", "max |u|", "|e| < 10 mrad from (s)"},
                   {}};
  for (PendulumCase& c : cases) {
    siso::PendulumControlParams p;
    p.law = c.law;
    p.s_scale = c.s_scale;
    p.seed = ctx.seed;
    if (c.law != PendulumLaw::smc) p.switching = switching;
    c.run = siso::simulate_pendulum(p, o);
    const auto& m = c.run.metrics;
    if (m.diverged) throw std::runtime_error("ch7-nfsmc: " + c.label + " diverged: " + m.failure);
    ctx.write(result, "pendulum-" + c.label + ".csv", trace_csv(c.run.trace, 0.0, o.horizon, kDecimation));
    ctx.write(result, "pendulum-" + c.label + "-zoom.csv", trace_csv(c.run.trace, kZoomFrom, kZoomTo, 1));
    c.settle = settling_time(c.run.trace, 0.01);
    table.rows.push_back({c.label, c.law == PendulumLaw::smc ? "— (Ψ = 0.05)" : sig(c.s_scale), sig(m.ise),
                          sig(m.max_abs_e_after * 1e3), sig(m.rms_e_after * 1e3), sig(m.tv_u), sig(m.chattering),
                          sig(m.max_abs_u), sig(c.settle)});
    result.details["pendulum"][c.label] = {{"s_scale", c.s_scale},
                                           {"ise", m.ise},
                                           {"max_abs_e_after_1s", m.max_abs_e_after},
                                           {"rms_e_after_1s", m.rms_e_after},
                                           {"tv_u", m.tv_u},
                                           {"chattering", m.chattering},
                                           {"max_abs_u", m.max_abs_u},
                                           {"settling_time_10mrad", c.settle}};
  }
  result.tables.push_back(table);
  const auto find = [&](const std::string& label) -> const PendulumCase& {
    return *std::find_if(cases.begin(), cases.end(), [&](const PendulumCase& c) { return c.label == label; });
  };
  const PendulumCase &smc = find("smc"), &fsmc = find("fsmc"), &nfsmc = find("nfsmc");
  const PendulumCase &fsmc_s = find("fsmc_steep"), &nfsmc_s = find("nfsmc_steep");
  const auto& ms = smc.run.metrics;
  const auto& mf = fsmc.run.metrics;
  const auto& mn = nfsmc.run.metrics;
  const auto& mfs = fsmc_s.run.metrics;
  const auto& mns = nfsmc_s.run.metrics;

  // The numbers the claims' declared comparisons read (pendulum: after 1 s, mrad; chattering TV(u)/s).
  const auto measure = [&](const std::string& key, const PendulumCase& c) {
    result.measured["max_e_" + key] = c.run.metrics.max_abs_e_after * 1e3;
    result.measured["rms_e_" + key] = c.run.metrics.rms_e_after * 1e3;
    result.measured["chattering_" + key] = c.run.metrics.chattering;
    result.measured["settling_" + key] = c.settle;
  };
  measure("smc", smc);
  measure("fsmc", fsmc);
  measure("nfsmc", nfsmc);
  measure("fsmc_steep", fsmc_s);
  measure("nfsmc_steep", nfsmc_s);
  const auto mrad = [](double v) { return sig(v * 1e3); };
  result.verdicts["tracking_improves"] = {
      "",  // decided by the claim's comparisons
      "max |e| / RMS e after 1 s: SMC " + mrad(ms.max_abs_e_after) + " / " + mrad(ms.rms_e_after) + ", FSMC " +
          mrad(mf.max_abs_e_after) + " / " + mrad(mf.rms_e_after) + ", NFSMC " + mrad(mn.max_abs_e_after) + " / " +
          mrad(mn.rms_e_after) + " mrad (steep switching: FSMC " + mrad(mfs.max_abs_e_after) + " / " +
          mrad(mfs.rms_e_after) + ", NFSMC " + mrad(mns.max_abs_e_after) + " / " + mrad(mns.rms_e_after) + " mrad)"};
  // Fig. 7.7: the FSMC chatters at some points, the NFSMC does not.
  const bool preset_chatters = mf.chattering > 10.0 * ms.chattering;
  result.verdicts["nfsmc_suppresses_chattering"] = {
      "",  // decided by the claim's comparisons
      "chattering index over the last second (TV(u)/s): with the preset switching SMC " + sig(ms.chattering) +
          ", FSMC " + sig(mf.chattering) + ", NFSMC " + sig(mn.chattering) + " (the FSMC " +
          (preset_chatters ? "chatters" : "does not chatter") + "); with the steep switching FSMC " +
          sig(mfs.chattering, 2) + ", NFSMC " + sig(mns.chattering) + " (" +
          sig(100.0 * (1.0 - mns.chattering / mfs.chattering)) + " % less)"};
  // Fig. 7.8: NFSMC better than SMC, same as FSMC, a slight delay in the error decay.
  const double t_s = smc.settle, t_f = fsmc.settle, t_n = nfsmc.settle;
  result.verdicts["nfsmc_error_like_fsmc_later"] = {
      "",  // decided by the claim's comparisons
      "max |e| / RMS e after 1 s: NFSMC " + mrad(mn.max_abs_e_after) + " / " + mrad(mn.rms_e_after) + ", FSMC " +
          mrad(mf.max_abs_e_after) + " / " + mrad(mf.rms_e_after) + ", SMC " + mrad(ms.max_abs_e_after) + " / " +
          mrad(ms.rms_e_after) + " mrad; |e| < 10 mrad from t = " + sig(t_n) + " s (NFSMC), " + sig(t_f) +
          " s (FSMC), " + sig(t_s) + " s (SMC)"};

  const std::vector<const PendulumCase*> preset = {&smc, &fsmc, &nfsmc}, steep = {&smc, &fsmc_s, &nfsmc_s};
  {
    PlotSpec p = pendulum_plot(ctx, "x_1 tracking, pendulum (thesis Fig. 7.6)", "rad", preset, "2");
    p.series.insert(p.series.begin(), {ctx.dir / "pendulum-smc.csv", "1", "4", "x_d"});
    ctx.render(result, "pendulum-tracking.svg", plot_script(p));
  }
  ctx.render(result, "pendulum-control.svg",
             plot_script(pendulum_plot(ctx, "control u (thesis Fig. 7.7)", "u", preset, "7")));
  ctx.render(result, "pendulum-error.svg",
             plot_script(pendulum_plot(ctx, "tracking error e (thesis Fig. 7.8)", "mrad", preset, "($5*1e3)")));
  ctx.render(result, "pendulum-error-after-1s.svg",
             plot_script(pendulum_plot(ctx, "tracking error e after the transient (thesis Fig. 7.8)", "mrad", preset,
                                       "($1 >= 1 ? $5*1e3 : 1/0)")));
  ctx.render(result, "pendulum-control-steep.svg",
             plot_script(pendulum_plot(ctx, "control u, steep switching (s_scale = 0.01)", "u", steep, "7")));
  ctx.render(result, "pendulum-control-steep-zoom.svg",
             plot_script(pendulum_plot(ctx, "control u, steep switching, 5.0-5.2 s (every sample)", "u", steep, "7",
                                       "-zoom")));
  ctx.render(result, "pendulum-error-steep.svg",
             plot_script(pendulum_plot(ctx, "tracking error e, steep switching", "mrad", steep, "($5*1e3)")));

  // The platform: conclusion 9's next step, beside the task-space ISMC.
  ctx.say("platform: task_nfsmc vs task_ismc on ch5_fast, 200 kg");
  ControllerSpec frozen = thesis_controller("task_nfsmc");
  frozen.params["network"]["learning_rate"] = 0.0;
  frozen.description = "task_nfsmc with its networks frozen at zero output: the fuzzy SMC alone";
  const std::vector<ComparedController> controllers = {{"ismc", "task_ismc", {}, {}},
                                                       {"nfsmc", "task_nfsmc", {}, {}},
                                                       {"fsmc", "task_nfsmc, learning rate 0", {}, frozen}};
  const PreparedScenario scenario = prepared_thesis_scenario("thesis/ch5_fast_loaded");
  const ControllerComparison c = compare_controllers(ctx, result, scenario, controllers, {.horizon = ctx.quick ? 1.0 : 0.0});
  const auto& ci = c.run("ismc", "loaded_200kg").summary;
  const auto& cn = c.run("nfsmc", "loaded_200kg").summary;
  const auto& cf = c.run("fsmc", "loaded_200kg").summary;
  const double ei = max_translation_error_mm(ci), en = max_translation_error_mm(cn), ef = max_translation_error_mm(cf);
  const auto rot_mrad = [](const SimSummary& r) {
    const auto& e = r.metrics.max_abs_error;
    return 1e3 * std::max({e[3], e[4], e[5]});
  };
  const double ri = rot_mrad(ci), rn = rot_mrad(cn), rf = rot_mrad(cf);
  const double chat_i = ci.metrics.effort.chattering, chat_n = cn.metrics.effort.chattering,
               chat_f = cf.metrics.effort.chattering;
  result.measured["platform_chattering_nfsmc"] = chat_n;
  result.measured["platform_chattering_fsmc"] = chat_f;
  result.measured["platform_max_e_mm_nfsmc"] = en;
  result.measured["platform_max_e_mm_fsmc"] = ef;
  result.measured["platform_max_rot_mrad_nfsmc"] = rn;
  result.measured["platform_max_rot_mrad_fsmc"] = rf;
  result.verdicts["platform_network_smooths"] = {
      "",  // decided by the claim's comparisons
      "ch5_fast, 200 kg + friction + 50 N, Ts = 0.1 ms: max translational error / rotational error / chattering: "
      "NFSMC " + sig(en) + " mm / " + sig(rn) + " mrad / " + sig(chat_n, 2) +
          " N/s; the same with its networks frozen (FSMC) " + sig(ef) + " mm / " + sig(rf) + " mrad / " +
          sig(chat_f, 2) + " N/s; task-space ISMC (6.59)-(6.62) " + sig(ei) + " mm / " + sig(ri) + " mrad / " +
          sig(chat_i, 2) + " N/s"};
  result.tables.push_back(max_error_table(c, "Platform, ch5_fast, 200 kg + friction + 50 N: max error after the "
                                             "settling window, peak force and chattering"));
  result.details["runs"] = comparison_details(c);
  const char* dofs[] = {"x", "z", "alpha"};
  for (const char* dof : dofs) {
    const bool rot = std::string(dof) == "alpha";
    PlotSpec p{std::string("tracking error ") + dof + ", ch5_fast, 200 kg", "t (s)", rot ? "mrad" : "mm", {}};
    for (const auto& cc : controllers)
      p.series.push_back({ctx.dir / c.run(cc.label, "loaded_200kg").trace_file, "1",
                          "($" + std::to_string(trace_column(std::string("e_") + dof)) + "*1e3)", cc.label});
    ctx.render(result, std::string("platform-error-") + dof + ".svg", plot_script(p));
  }
  for (const auto& cc : controllers) {
    PlotSpec f{"leg forces, " + cc.label + ", ch5_fast, 200 kg", "t (s)", "kN", {}};
    f.series = leg_force_series(ctx.dir / c.run(cc.label, "loaded_200kg").trace_file);
    ctx.render(result, "platform-forces-" + cc.label + ".svg", plot_script(f));
  }
  return result;
}

}  // namespace

StudyDefinition ch7_nfsmc_study() {
  return {
      .name = "ch7-nfsmc",
      .section = "7.6, Figs. 7.6-7.8; conclusion 9",
      .title = "Classical SMC vs fuzzy SMC vs neuro-fuzzy SMC; the NFSMC on the platform",
      .conditions =
          "Pendulum (7.27)-(7.30) tracking x_d = sin t from x(0) = [0.5, 0] (the thesis gives no reference), "
          "sampled at Ts = 1 ms on RK4 (0.1 ms steps), 10 s, s = 5e + e'. SMC: u = 40 sat(s/0.05) (7.31). FSMC: "
          "u = 40 f(s/s_scale) with the 5-term switching `scenarios/thesis/controllers/ch7_fsmc_switching.fis` "
          "(ours: Figs. 7.3-7.4 are not numeric; its ZERO term spans |s| < Ψ = 0.05 at s_scale = 0.1). NFSMC: the "
          "same plus a 5-neuron network fed (λe, e')/s_scale and trained every sample on the differenced s' with "
          "η = 1/(|s/s_scale| + 1) and learning rate 0.1/s, initial weights from the seed (docs/nfsmc.md). "
          "'Steep' rows: the same fuzzy system at s_scale = 0.01. Metrics after t = 1 s; chattering index = "
          "TV(u) over the last second. Platform: `scenarios/thesis/ch5_fast_loaded.json` (ch5_fast, 200 kg, "
          "friction (5.64), 50 N, Ts = 0.1 ms, 5 s), `task_ismc` (6.59)-(6.62) vs the preset `task_nfsmc` (ours) "
          "and the same with its networks frozen. The thesis gives no numbers, only its reading of the figures.",
      .figures = {},
      .claims = {{"tracking_improves", "7.6 text, Fig. 7.6",
                  "The tracking performance improves from classical SMC to FSMC and then to NFSMC.",
                  "With the switching of docs/nfsmc.md the three track within a few mrad of each other: (7.31) and "
                  "the fuzzy laws have no equivalent-control term, so each holds s where its own gain balances the "
                  "equivalent control, and the network trained on s' (not on s) does not move that balance: it "
                  "learns to stop s from changing, wherever s is.",
                  {{.what = "NFSMC below SMC in RMS error", .lhs = "rms_e_nfsmc", .relation = Relation::less, .rhs = "rms_e_smc", .factor = 1.0, .main = true},
                   {.what = "FSMC below SMC in max error", .lhs = "max_e_fsmc", .relation = Relation::less, .rhs = "max_e_smc", .factor = 1.0, .main = false},
                   {.what = "FSMC below SMC in RMS error", .lhs = "rms_e_fsmc", .relation = Relation::less, .rhs = "rms_e_smc", .factor = 1.0, .main = false},
                   {.what = "NFSMC below FSMC in max error", .lhs = "max_e_nfsmc", .relation = Relation::less, .rhs = "max_e_fsmc", .factor = 1.0, .main = false},
                   {.what = "NFSMC below FSMC in RMS error", .lhs = "rms_e_nfsmc", .relation = Relation::less, .rhs = "rms_e_fsmc", .factor = 1.0, .main = false}}},
                 {"nfsmc_suppresses_chattering", "7.6 text, Fig. 7.7",
                  "The FSMC has appreciable chattering at some points; the NFSMC, with the same fuzzy system, "
                  "suppresses it.",
                  "Sampled at 1 ms, the preset fuzzy switching (ZERO spanning the boundary layer) does not chatter, "
                  "so there is nothing to suppress; made ten times steeper it chatters, and the network brings the "
                  "index back to that of a loop that does not chatter (the SMC's): trained on s', it damps the "
                  "changes of s that a chatter is made of.",
                  {{.what = "the NFSMC suppresses the FSMC's chattering: below a tenth of it (steep switching)", .lhs = "chattering_nfsmc_steep", .relation = Relation::less, .rhs = "chattering_fsmc_steep", .factor = 0.1, .main = true},
                   {.what = "the FSMC has appreciable chattering (preset switching): above ten times the SMC's", .lhs = "chattering_fsmc", .relation = Relation::greater, .rhs = "chattering_smc", .factor = 10.0, .main = false},
                   {.what = "the NFSMC suppresses it with the preset switching too", .lhs = "chattering_nfsmc", .relation = Relation::less, .rhs = "chattering_fsmc", .factor = 0.1, .main = false}}},
                 {"nfsmc_error_like_fsmc_later", "7.6 text, Fig. 7.8",
                  "The NFSMC tracks better than the classical SMC and like the FSMC, at the cost of a slight delay in "
                  "the error decay.",
                  "Like the FSMC, the NFSMC has a smaller peak error than the SMC after the transient but a larger "
                  "RMS error: inside the boundary layer the SMC's gain K/Ψ = 800 is steeper than the fuzzy "
                  "surface's, so it holds s closer to zero on average. The NFSMC does track like the FSMC, and "
                  "reaches a few ms later: the network trained on s' resists the reaching phase too (its output "
                  "grows with s − s(0)), which is the delay the thesis reports.",
                  {{.what = "NFSMC like FSMC: max error at most 25 % above", .lhs = "max_e_nfsmc", .relation = Relation::less_equal, .rhs = "max_e_fsmc", .factor = 1.25, .main = true},
                   {.what = "NFSMC like FSMC: max error at most 25 % below", .lhs = "max_e_nfsmc", .relation = Relation::greater_equal, .rhs = "max_e_fsmc", .factor = 0.75, .main = true},
                   {.what = "NFSMC like FSMC: RMS error at most 25 % above", .lhs = "rms_e_nfsmc", .relation = Relation::less_equal, .rhs = "rms_e_fsmc", .factor = 1.25, .main = false},
                   {.what = "NFSMC like FSMC: RMS error at most 25 % below", .lhs = "rms_e_nfsmc", .relation = Relation::greater_equal, .rhs = "rms_e_fsmc", .factor = 0.75, .main = false},
                   {.what = "NFSMC better than SMC in max error", .lhs = "max_e_nfsmc", .relation = Relation::less, .rhs = "max_e_smc", .factor = 1.0, .main = false},
                   {.what = "NFSMC better than SMC in RMS error", .lhs = "rms_e_nfsmc", .relation = Relation::less, .rhs = "rms_e_smc", .factor = 1.0, .main = false},
                   {.what = "a slight delay: NFSMC within 10 mrad later than the FSMC", .lhs = "settling_nfsmc", .relation = Relation::greater, .rhs = "settling_fsmc", .factor = 1.0, .main = false}}},
                 {"platform_network_smooths", "conclusion 9 (proposed, not shown in the thesis)",
                  "On the platform the NFSMC's networks remove the chattering of the fuzzy SMC without losing its "
                  "tracking.",
                  "Not a thesis result: the thesis names the NFSMC on the platform as future work. The preset's "
                  "networks reduce the chattering about fivefold but do not remove it (over 1e7 N/s remains), and the "
                  "rotation error grows by more than 10 %. The networks' "
                  "output scale is a knob per axis: the preset's 3 N*m on the rotations keeps their error at the "
                  "FSMC's, 30 N*m makes it five times larger (docs/nfsmc.md); the robust design "
                  "(examples/robust_nfsmc.json) tunes all six.",
                  {{.what = "the networks remove the chattering: below 1 % of the fuzzy SMC's", .lhs = "platform_chattering_nfsmc", .relation = Relation::less, .rhs = "platform_chattering_fsmc", .factor = 0.01, .main = true},
                   {.what = "they reduce it at all", .lhs = "platform_chattering_nfsmc", .relation = Relation::less, .rhs = "platform_chattering_fsmc", .factor = 1.0, .main = false},
                   {.what = "without losing tracking: translation error within 10 % of the fuzzy SMC's", .lhs = "platform_max_e_mm_nfsmc", .relation = Relation::less_equal, .rhs = "platform_max_e_mm_fsmc", .factor = 1.1, .main = false},
                   {.what = "without losing tracking: rotation error within 10 % of the fuzzy SMC's", .lhs = "platform_max_rot_mrad_nfsmc", .relation = Relation::less_equal, .rhs = "platform_max_rot_mrad_fsmc", .factor = 1.1, .main = false}}}},
      .run = run,
  };
}

}  // namespace sptune
