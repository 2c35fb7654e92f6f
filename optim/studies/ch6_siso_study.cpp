// ch6-siso — thesis 6.3.5, Figs. 6.3-6.7: the SISO ISMC benchmark, LQR, the
// Choi-type LMI design, the thesis' published GA design, a rerun of the
// thesis GA as stated and sptune's well-posed GA design (run_lmi_comparison),
// in three settings: the default, with an actuator limit, and with the LQR
// gain kept and a preference for smooth control.
#include <cmath>
#include <stdexcept>

#include "lib/config/input_error.hpp"

#include "optim/siso/lmi_comparison_files.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/study_registry.hpp"

namespace sptune {
namespace {

struct Variant {
  const char* folder;
  const char* description;
  void (*apply)(LmiComparisonOptions&);
};
const Variant kVariants[] = {
    {"default", "K tuned too, no actuator limit", [](LmiComparisonOptions&) {}},
    {"u-max-5", "K tuned too, |u| ≤ 5 along the run", [](LmiComparisonOptions& o) { o.u_max = 5.0; }},
    {"fixed-k-prefer-tv", "LQR K kept (as the thesis), preference 1,3,1 on ISE, TV(u), u_m",
     [](LmiComparisonOptions& o) {
       o.optimise_K = false;
       o.prefer = {1, 3, 1};
     }},
};

std::vector<std::string> metric_row(const std::string& variant, const ComparedDesign& d) {
  return {variant, d.name, sig(d.metrics.ise), sig(d.metrics.tv_u, 2), sig(d.metrics.max_abs_u),
          d.has_surface ? sig(d.u_m) : "—", d.decay.certified ? sig(d.decay.alpha) : "none"};
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  StudyTable table{"The five designs in each setting (Ts = 1 ms, 5 s)",
                   {"setting", "design", "ISE", "TV(u)", "max |u|", "u_m", "certified decay α* (1/s)"},
                   {}};
  std::map<std::string, LmiComparison> runs;
  for (const Variant& v : kVariants) {
    if (ctx.quick && std::string(v.folder) != "default") continue;  // one setting is enough to check the path
    LmiComparisonOptions o;
    o.seed = ctx.seed;
    o.threads = ctx.threads;
    if (ctx.quick) {
      o.population = 12;
      o.generations = 4;
      o.thesis_generations = 3;
      o.refine_evaluations = 5;
      o.horizon = 2.0;
    }
    v.apply(o);
    ctx.say(std::string("comparison, ") + v.description);
    const std::string folder = v.folder;
    LmiComparison c;
    try {
      c = run_lmi_comparison(o);
    } catch (const InputError&) {
      throw;
    } catch (const std::runtime_error& e) {  // no feasible design in this setting: a finding, not a failure
      result.details[folder] = {{"error", e.what()}};
      continue;
    }
    for (const auto& d : c.designs) ctx.write(result, folder + "/" + lmi_trace_file(d), lmi_trace_csv(d));
    nlohmann::json cj = comparison_json(c);
    ctx.write(result, folder + "/sptune_ga_front.csv", lmi_front_csv(c));
    ctx.write(result, folder + "/comparison.md", comparison_markdown(c));
    for (const auto& [name, script] : lmi_plot_scripts(c, ctx.dir / folder)) ctx.render(result, folder + "/" + name, script);
    for (const auto& d : c.designs) table.rows.push_back(metric_row(folder, d));
    result.details[folder] = {{"K_lqr", std::vector<double>(c.lqr.K.data(), c.lqr.K.data() + c.lqr.K.size())},
                              {"designs", cj["designs"]}};
    runs.emplace(folder, std::move(c));
  }
  result.tables.push_back(table);

  if (!runs.count("default")) throw std::runtime_error("ch6-siso: the default comparison has no result");
  const LmiComparison& base = runs.at("default");
  for (int i = 0; i < 3; ++i) result.measured["lqr_k" + std::to_string(i + 1)] = base.lqr.K(0, i);
  const ComparedDesign& rerun = base.design("thesis_ga_rerun");
  result.measured["rerun_k1"] = rerun.params.K1;
  result.measured["rerun_g_norm"] = rerun.params.G.norm();

  // "The GA gives better results than the LMI design": per setting, on ISE,
  // TV(u), u_m and the certified decay rate.
  const auto beats = [](const ComparedDesign& a, const ComparedDesign& lmi) {
    int n = 0;
    n += a.metrics.ise < lmi.metrics.ise;
    n += a.metrics.tv_u < lmi.metrics.tv_u;
    n += a.u_m < lmi.u_m;
    n += a.decay.alpha > lmi.decay.alpha;
    return n;
  };
  const ComparedDesign& lmi = base.design("lmi");
  const ComparedDesign& th = base.design("thesis_ga");  // the published GA design
  const int thesis_wins = beats(th, lmi);
  const auto limited = runs.find("u-max-5");
  const int sptune_limit_wins =
      limited == runs.end() ? 0 : beats(limited->second.design("sptune_ga"), limited->second.design("lmi"));
  // The claim is about the thesis' GA design: its four comparisons decide;
  // sptune's own GA design is reported beside them, not judged with them.
  result.measured["ise_thesis_ga"] = th.metrics.ise;
  result.measured["ise_lmi"] = lmi.metrics.ise;
  result.measured["tv_u_thesis_ga"] = th.metrics.tv_u;
  result.measured["tv_u_lmi"] = lmi.metrics.tv_u;
  result.measured["u_m_thesis_ga"] = th.u_m;
  result.measured["u_m_lmi"] = lmi.u_m;
  result.measured["decay_thesis_ga"] = th.decay.alpha;
  result.measured["decay_lmi"] = lmi.decay.alpha;
  result.verdicts["ga_beats_lmi"] = {
      "",  // decided by the claim's comparisons
      "the thesis' published GA design beats the LMI design on " + std::to_string(thesis_wins) +
          " of 4 metrics (ISE, TV(u), u_m, α*); sptune's GA design with |u| ≤ 5 " +
          (limited == runs.end() ? std::string("found no feasible design")
                                 : "on " + std::to_string(sptune_limit_wins) + " of 4")};
  // Decided by the claims' comparisons.
  const double chatter_ratio = th.metrics.tv_u / std::max(lmi.metrics.tv_u, 1e-12);
  result.verdicts["chatter_free"] = {
      "", "published design: TV(u) = " + sig(th.metrics.tv_u, 2) + " over 5 s with K1 = " + sig(th.params.K1) + " (" +
              sig(chatter_ratio, 2) + "x the LMI design's)"};
  const ComparedDesign& lqr = base.design("lqr");
  result.measured["ise_lqr"] = lqr.metrics.ise;
  // "Close to the desired decay, compared with the LMI design": how far each is from the LQR loop's.
  result.measured["ise_gap_thesis_ga"] = std::abs(th.metrics.ise - lqr.metrics.ise);
  result.measured["ise_gap_lmi"] = std::abs(lmi.metrics.ise - lqr.metrics.ise);
  result.measured["decay_gap_thesis_ga"] = std::abs(th.decay.alpha - lqr.decay.alpha);
  result.measured["decay_gap_lmi"] = std::abs(lmi.decay.alpha - lqr.decay.alpha);
  result.verdicts["decay_close"] = {
      "", "ISE: published design " + sig(th.metrics.ise) + ", nominal LQR loop " + sig(lqr.metrics.ise) +
              ", LMI design " + sig(lmi.metrics.ise) + "; certified decay α*: published " + sig(th.decay.alpha) +
              ", LQR " + sig(lqr.decay.alpha) + ", LMI " + sig(lmi.decay.alpha) + " 1/s"};
  return result;
}

}  // namespace

StudyDefinition ch6_siso_study() {
  const std::string why_rerun =
      "The thesis' fitness (6.11) is degenerate: c_s scales with |G| while u_m does not and u1 depends only on "
      "sign(s), so the fitness improves without limit as G shrinks and K1 falls to its bound (docs/siso-lmi.md).";
  return {
      .name = "ch6-siso",
      .section = "6.3.5, Figs. 6.3-6.7",
      .title = "SISO ISMC benchmark: LMI design vs the thesis' GA vs sptune's GA",
      .conditions =
          "The Choi plant of 6.3.5 (docs/siso-lmi.md) with its time-varying uncertainty, x(0) = [0, 0, 1], Ts = 1 ms, 5 s, "
          "the sampled ISMC on RK4; LQR with Q = I, R = 1 (SLICOT), the Choi-type guaranteed-cost LMI design (SDPA), "
          "the published GA design G = [1.12 0.188 0.577], K1 = 6.9109, a rerun of the thesis GA as stated "
          "(population 20, 100 generations, pc 0.8, pm 0.2) and sptune's NSGA-II design (ISE, TV(u), u_m; K1 above "
          "the bound (6.21); certified decay ≥ 0.95x the LQR loop's). Three settings, one sub-folder each: "
          "`default`, `u-max-5` (|u| ≤ 5), `fixed-k-prefer-tv` (LQR K kept, weights 1,3,1). Method and decisions: "
          "docs/siso-lmi.md; `sptune compare-lmi` runs one setting by hand.",
      .figures = {{"lqr_k1", "LQR gain K1", "6.3.5 text", 0.1176, "", ""},
                  {"lqr_k2", "LQR gain K2", "6.3.5 text", 1.2966, "", ""},
                  {"lqr_k3", "LQR gain K3", "6.3.5 text", 1.8956, "", ""},
                  {"rerun_k1", "switching gain K1 of the thesis GA (rerun as stated)", "6.3.5 text", 6.9109, "",
                   why_rerun},
                  {"rerun_g_norm", "|G| of the thesis GA (rerun as stated; published G = [1.12 0.188 0.577])",
                   "6.3.5 text", std::sqrt(1.12 * 1.12 + 0.188 * 0.188 + 0.577 * 0.577), "", why_rerun}},
      .claims = {{"ga_beats_lmi", "6.3.5 and 6.7",
                  "The GA design gives better results than the LMI design.",
                  "The published GA design loses to the LMI design on every metric. A GA design can win, but only "
                  "with a well-posed formulation: sptune's, with an actuator limit (its score is in the evidence; "
                  "it is not the thesis' design).",
                  {{.what = "lower ISE than the LMI design", .lhs = "ise_thesis_ga", .relation = Relation::less,
                    .rhs = "ise_lmi"},
                   {.what = "lower control variation TV(u)", .lhs = "tv_u_thesis_ga", .relation = Relation::less,
                    .rhs = "tv_u_lmi"},
                   {.what = "lower peak control u_m", .lhs = "u_m_thesis_ga", .relation = Relation::less, .rhs = "u_m_lmi"},
                   {.what = "higher certified decay rate α*", .lhs = "decay_thesis_ga", .relation = Relation::greater,
                    .rhs = "decay_lmi"}}},
                 {"chatter_free", "6.3.5, Fig. 6.7", "The control signal is smooth and chatter free.",
                  "Sampled at 1 ms, the sign law switches u by ±K1 at almost every sample; the thesis' figure needs a "
                  "continuous-time simulation or a boundary layer the text does not mention.",
                  {{.what = "smoother than the LMI design: lower TV(u)", .lhs = "tv_u_thesis_ga",
                    .relation = Relation::less, .rhs = "tv_u_lmi", .main = true}}},
                 {"decay_close", "6.3.5 text",
                  "The decay of the states is very close to the desired one, compared with the LMI design.",
                  "",
                  {{.what = "very close to the desired (nominal LQR) decay: ISE within 5 % of the LQR loop's",
                    .lhs = "ise_thesis_ga", .relation = Relation::less_equal, .rhs = "ise_lqr", .factor = 1.05,
                    .main = true},
                   {.what = "and not faster than desired: ISE at least 0.95 of the LQR loop's", .lhs = "ise_thesis_ga",
                    .relation = Relation::greater_equal, .rhs = "ise_lqr", .factor = 0.95},
                   {.what = "closer to it than the LMI design: ISE nearer the LQR loop's", .lhs = "ise_gap_thesis_ga",
                    .relation = Relation::less, .rhs = "ise_gap_lmi"},
                   {.what = "closer to it than the LMI design: certified decay rate α* nearer the LQR loop's",
                    .lhs = "decay_gap_thesis_ga", .relation = Relation::less, .rhs = "decay_gap_lmi"}}}},
      .run = run,
  };
}

}  // namespace sptune
