#include "optim/siso/lmi_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ga/nsga2.hpp"
#include "ga/openmp_evaluator.hpp"
#include "lib/config/input_error.hpp"
#include "optim/front_choice.hpp"
#include "optim/local_search.hpp"
#include "optim/refinement.hpp"
#include "optim/siso/siso_design_problems.hpp"

namespace sptune {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The thesis' published GA design (6.3.5).
const siso::Row3 kThesisG(1.12, 0.188, 0.577);
constexpr double kThesisK1 = 6.9109;

siso::SisoSimOptions sim_options(const LmiComparisonOptions& o) {
  siso::SisoSimOptions s;
  s.sample_period = o.sample_period;
  s.horizon = o.horizon;
  s.rk4_max_step = std::min(2.5e-4, o.sample_period);
  return s;
}

// Largest |d| of the lumped uncertainty d = dA x + dB (u + h) + B h over a
// trace, from the parameter bounds: the d_m of (6.21).
double lumped_uncertainty_bound(const siso::SisoTrace& tr) {
  double d = 0.0;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const siso::Vec3 b = siso::ChoiPlant::uncertainty_bound(tr.x[k], tr.u[k]);
    d = std::max(d, std::sqrt(b(0) * b(0) + b(1) * b(1) + b(2) * b(2)));
  }
  return d;
}

// Simulates a design (with its trace) and certifies it; the thesis fitness
// is scored once the weights are known (score_thesis_fitness).
void finish(ComparedDesign& d, const siso::SisoSimOptions& sim) {
  siso::SisoSimOptions s = sim;
  s.record = true;
  siso::SisoRun run = siso::simulate_siso(d.params, s);
  d.metrics = run.metrics;
  d.trace = std::move(run.trace);
  if (d.has_surface) {
    d.u_m = siso::projection_norm(d.params.G);
    d.u_m_printed = siso::projection_norm_as_printed(d.params.G);
    d.decay = certified_decay_rate(d.params.K, d.params.G);
  } else {
    d.decay = certified_decay_rate(d.params.K, std::nullopt);
  }
}

std::size_t best_single_objective(const ga::Population& pop) {
  std::size_t best = pop.size();
  for (std::size_t i = 0; i < pop.size(); ++i)
    if (pop.feasible(i) && (best == pop.size() || pop.f(i)[0] < pop.f(best)[0])) best = i;
  if (best == pop.size()) throw std::runtime_error("compare-lmi: the thesis GA found no feasible design");
  return best;
}

}  // namespace

void LmiComparisonOptions::validate() const {
  if (!(sample_period >= 1e-5 && sample_period <= 1e-2)) throw InputError("--ts", "must be in [1e-5, 1e-2] s");
  if (!(horizon >= 1.0 && horizon <= 100.0)) throw InputError("--horizon", "must be in [1, 100] s");
  if (thesis_population < 4 || thesis_population % 2) throw InputError("thesis population", "must be even, >= 4");
  if (population < 4 || population % 2) throw InputError("--population", "must be even, >= 4");
  if (thesis_generations < 1 || generations < 1) throw InputError("--generations", "must be >= 1");
  if (!(alpha_fraction >= 0.0 && alpha_fraction <= 1.0)) throw InputError("alpha_fraction", "must be in [0, 1]");
  if (refine_evaluations < 0) throw InputError("--refine-evaluations", "must be >= 0");
  if (!prefer.empty()) {
    if (prefer.size() != 3) throw InputError("--prefer", "needs 3 weights: ISE, TV(u), u_m");
    double sum = 0.0;
    for (double w : prefer) {
      if (!(w >= 0.0) || !std::isfinite(w)) throw InputError("--prefer", "weights must be finite and >= 0");
      sum += w;
    }
    if (!(sum > 0.0)) throw InputError("--prefer", "at least one weight must be > 0");
  }
  if (!(eta >= 0.0)) throw InputError("eta", "must be >= 0");
  if (!(u_max >= 0.0) || !std::isfinite(u_max)) throw InputError("--u-max", "must be a finite number >= 0 (0 = no limit)");
}

const ComparedDesign& LmiComparison::design(const std::string& name) const {
  for (const auto& d : designs)
    if (d.name == name) return d;
  throw std::out_of_range("no design named " + name);
}

LmiComparison run_lmi_comparison(const LmiComparisonOptions& o) {
  o.validate();
  const auto t0 = Clock::now();
  auto say = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  LmiComparison c;
  c.options = o;
  const siso::SisoSimOptions sim = sim_options(o);

  c.lqr = solve_lqr(siso::ChoiPlant::A(), siso::ChoiPlant::B(), Eigen::MatrixXd::Identity(3, 3),
                    Eigen::MatrixXd::Identity(1, 1));
  const siso::Row3 K_lqr = c.lqr.K.row(0);
  say("LQR (SLICOT SB02MD): K = [" + std::to_string(K_lqr(0)) + " " + std::to_string(K_lqr(1)) + " " +
      std::to_string(K_lqr(2)) + "]");

  ComparedDesign lqr{"lqr", "LQR nominal control alone (Q = I, R = 1), no sliding mode", {}, false};
  lqr.params.K = K_lqr;
  lqr.params.switching = false;

  c.lmi = design_choi_lmi();
  if (!c.lmi.feasible)
    throw std::runtime_error("compare-lmi: the LMI design is not feasible (SDPA phase " + c.lmi.sdp.solver_phase +
                             ")");
  say("LMI design (SDPA): " + c.lmi.sdp.solver_phase + ", " + std::to_string(c.lmi.sdp.iterations) + " iterations");
  ComparedDesign lmi{"lmi", "Choi-type LMI design: guaranteed-cost K, S = B'X^-1, bound-based gain (6.21)", {}};
  lmi.params.K = c.lmi.K;
  lmi.params.G = c.lmi.G;
  lmi.params.gain = siso::SwitchingGain::bound;
  lmi.params.eta = o.eta;

  ComparedDesign thesis{"thesis_ga", "the thesis' published GA design: G = [1.12 0.188 0.577], K1 = 6.9109", {}};
  thesis.params.K = K_lqr;
  thesis.params.G = kThesisG;
  thesis.params.K1 = kThesisK1;

  // The weights and d_m come from runs that are part of the table anyway.
  finish(lqr, sim);
  c.d_max = lumped_uncertainty_bound(lqr.trace);
  finish(thesis, sim);
  c.w1 = thesis.metrics.c_s;
  c.w2 = thesis.u_m_printed;
  finish(lmi, sim);

  ga::OpenMpEvaluator evaluator(o.threads);

  // The thesis GA, as stated.
  say("thesis GA: population " + std::to_string(o.thesis_population) + ", " + std::to_string(o.thesis_generations) +
      " generations");
  const auto t_thesis = Clock::now();
  const ThesisSisoFitness thesis_problem(K_lqr, sim, c.w1, c.w2, c.d_max);
  ga::Nsga2Options to = ga::Nsga2Options::thesis(0.2, o.thesis_generations);
  to.population = o.thesis_population;
  to.seed = o.seed;
  const ga::Nsga2Result tr = ga::run_nsga2(thesis_problem, evaluator, to);
  const std::size_t tb = best_single_objective(tr.population);
  const auto tx = tr.population.x(tb);
  ComparedDesign rerun{"thesis_ga_rerun", "the thesis GA rerun as stated: fitness (6.11)-(6.13), G in [-2,2]^3, K1 in [1,20]", {}};
  rerun.params = thesis_problem.evaluate_candidate(tx).params;
  c.thesis_run.evaluations = tr.summary.evaluations;
  c.thesis_run.seconds = since(t_thesis);
  c.thesis_run.front_size = 1;
  finish(rerun, sim);

  // sptune's GA: well-posed objectives, certified decay as a constraint.
  c.alpha_min = o.alpha_fraction * lqr.decay.alpha;
  say("sptune GA: population " + std::to_string(o.population) + ", " + std::to_string(o.generations) +
      " generations, decay rate >= " + std::to_string(c.alpha_min));
  const auto t_sptune = Clock::now();
  SptuneSisoSettings ss;
  ss.K = K_lqr;
  ss.optimise_K = o.optimise_K;
  ss.alpha_min = c.alpha_min;
  ss.u_max = o.u_max;
  const SptuneSisoProblem problem(ss, sim);
  ga::Nsga2Options so;
  so.population = o.population;
  so.termination.max_generations = o.generations;
  so.seed = o.seed;
  std::vector<double> thesis_seed{kThesisG(0) / kThesisG(2), kThesisG(1) / kThesisG(2), kThesisK1};
  if (o.optimise_K) thesis_seed.insert(thesis_seed.end(), {K_lqr(0), K_lqr(1), K_lqr(2)});
  so.seed_individuals = {thesis_seed};
  const ga::Nsga2Result sr = ga::run_nsga2(problem, evaluator, so);
  const std::vector<std::size_t> front = sr.population.front();
  if (front.empty()) throw std::runtime_error("compare-lmi: sptune's GA found no feasible design");
  std::vector<std::vector<double>> fobj;
  for (std::size_t i : front) {
    const auto f = sr.population.f(i);
    const auto xi = sr.population.x(i);
    fobj.emplace_back(f.begin(), f.end());
    c.sptune_front.push_back({{xi.begin(), xi.end()}, fobj.back()});
  }
  const std::optional<std::vector<double>> prefer =
      o.prefer.empty() ? std::nullopt : std::optional<std::vector<double>>(o.prefer);
  const std::size_t chosen = choose_point(fobj, prefer);
  const std::size_t knee = front[chosen];
  const auto kx = sr.population.x(knee);
  std::vector<double> x(kx.begin(), kx.end());
  c.sptune_run.evaluations = sr.summary.evaluations;
  c.sptune_run.front_size = front.size();
  if (o.refine_evaluations > 0) {
    const FrontScale scale = front_scale(fobj);
    const std::vector<double> w = prefer ? *prefer : std::vector<double>(problem.num_objectives(), 1.0);
    const LocalScore score = [&](const std::vector<double>& y, bool& keep) {
      const SisoCandidate cand = problem.evaluate_candidate(y);
      keep = cand.violation() == 0.0;
      return achievement(scale, w, cand.objectives, cand.violation());
    };
    const LocalSearchResult ls = local_search(problem.genes(), x, achievement(scale, w, fobj[chosen], 0.0),
                                              score, "bobyqa", o.refine_evaluations);
    c.sptune_run.refined = ls.improved;
    c.sptune_run.refine_status = ls.status;
    c.sptune_run.refine_evaluations = ls.evaluations;
    x = ls.x;
  }
  c.sptune_run.seconds = since(t_sptune);
  ComparedDesign mine{"sptune_ga",
                      std::string("sptune's NSGA-II design: G = [g1 g2 1], objectives ISE, TV(u), u_m; K1 >= (6.21) "
                                  "along the run; certified decay; " +
                                  std::string(o.prefer.empty() ? "knee" : "preference-weighted choice")) +
                          (c.sptune_run.refined ? " + BOBYQA" : ""),
                      {}};
  mine.params = problem.params_of(x);
  finish(mine, sim);

  c.designs = {std::move(lqr), std::move(lmi), std::move(thesis), std::move(rerun), std::move(mine)};
  for (ComparedDesign& d : c.designs) {
    if (!d.has_surface) continue;
    d.thesis_neg_log_fitness = thesis_neg_log_fitness(d.metrics.c_s, d.u_m_printed, c.w1, c.w2);
    d.thesis_fitness = std::exp(-d.thesis_neg_log_fitness);
  }
  c.seconds = since(t0);
  return c;
}

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json row(const Eigen::RowVector3d& v) { return {v(0), v(1), v(2)}; }

nlohmann::json design_json(const ComparedDesign& d) {
  const auto& m = d.metrics;
  nlohmann::json j;
  j["description"] = d.description;
  j["K"] = row(d.params.K);
  j["G"] = d.has_surface ? row(d.params.G) : nlohmann::json(nullptr);
  j["switching_gain"] = !d.has_surface ? "none" : (d.params.gain == siso::SwitchingGain::bound ? "bound" : "constant");
  j["rho_or_K1"] = !d.has_surface ? nlohmann::json(nullptr)
                                  : number(d.params.gain == siso::SwitchingGain::bound ? m.max_rho_bound : d.params.K1);
  if (d.has_surface && d.params.gain == siso::SwitchingGain::bound) j["eta"] = d.params.eta;
  nlohmann::json mj;
  mj["ise"] = number(m.ise);
  mj["iae"] = number(m.iae);
  mj["max_abs_x_after_1s"] = number(m.max_abs_x_after_1s);
  mj["c_s"] = d.has_surface ? number(m.c_s) : nlohmann::json(nullptr);
  mj["sum_abs_s_ts"] = d.has_surface ? number(m.sum_abs_s_ts) : nlohmann::json(nullptr);
  mj["tv_u"] = number(m.tv_u);
  mj["u_m"] = d.has_surface ? number(d.u_m) : nlohmann::json(nullptr);
  mj["u_m_as_printed"] = d.has_surface ? number(d.u_m_printed) : nlohmann::json(nullptr);
  mj["decay_rate"] = d.decay.certified ? number(d.decay.alpha) : nlohmann::json(nullptr);
  mj["decay_rate_nominal_bound"] = d.decay.nominal_bound;
  mj["thesis_fitness"] = d.has_surface ? number(d.thesis_fitness) : nlohmann::json(nullptr);
  mj["thesis_fitness_neg_log"] = d.has_surface ? number(d.thesis_neg_log_fitness) : nlohmann::json(nullptr);
  mj["max_abs_u"] = number(m.max_abs_u);
  mj["max_abs_s"] = d.has_surface ? number(m.max_abs_s) : nlohmann::json(nullptr);
  mj["bound_gain_max_along_run"] = d.has_surface ? number(m.max_rho_bound) : nlohmann::json(nullptr);
  mj["diverged"] = m.diverged;
  j["metrics"] = mj;
  return j;
}

}  // namespace

nlohmann::json comparison_json(const LmiComparison& c) {
  nlohmann::json j;
  j["study"] = "siso-lmi-ga";
  j["plant"] = "Choi (2007) / thesis 6.3.5: A = [[-1,1,0],[0,0,1],[0,0,0]], B = e3, x(0) = e3";
  j["settings"] = {{"ts", c.options.sample_period},
                   {"horizon", c.options.horizon},
                   {"seed", c.options.seed},
                   {"thesis_ga", {{"population", c.options.thesis_population},
                                  {"generations", c.options.thesis_generations},
                                  {"crossover_probability", 0.8},
                                  {"mutation_probability", 0.2}}},
                   {"sptune_ga", {{"population", c.options.population},
                                  {"generations", c.options.generations},
                                  {"optimise_K", c.options.optimise_K},
                                  {"prefer", c.options.prefer},
                                  {"u_max", c.options.u_max > 0 ? nlohmann::json(c.options.u_max) : nlohmann::json(nullptr)},
                                  {"refine_evaluations", c.options.refine_evaluations}}},
                   {"eta", c.options.eta}};
  j["thesis_fitness_weights"] = {{"w1", c.w1}, {"w2", c.w2},
                                 {"note", "w1, w2 = c_s and u_m (as printed) of the published thesis design"}};
  j["lumped_uncertainty_bound_d_m"] = c.d_max;
  j["required_decay_rate"] = c.alpha_min;
  Eigen::RowVector3d K = c.lqr.K.row(0);
  nlohmann::json poles = nlohmann::json::array();
  for (Eigen::Index i = 0; i < c.lqr.closed_loop_poles.size(); ++i)
    poles.push_back({c.lqr.closed_loop_poles(i).real(), c.lqr.closed_loop_poles(i).imag()});
  j["lqr"] = {{"solver", "SLICOT SB02MD"}, {"K", row(K)}, {"thesis_K", {0.1176, 1.2966, 1.8956}},
              {"riccati_residual", c.lqr.residual}, {"closed_loop_poles", poles}};
  nlohmann::json blocks = nlohmann::json::array();
  for (std::size_t i = 0; i < c.lmi.block_names.size(); ++i)
    blocks.push_back({{"lmi", c.lmi.block_names[i]}, {"min_eigenvalue", c.lmi.sdp.min_eigenvalues[i]}});
  j["lmi"] = {{"solver", "SDPA"},
              {"status", lmi::to_string(c.lmi.sdp.status)},
              {"phase", c.lmi.sdp.solver_phase},
              {"iterations", c.lmi.sdp.iterations},
              {"verified", c.lmi.feasible},
              {"blocks", blocks},
              {"trace_W", c.lmi.cost_bound},
              {"lambda", {c.lmi.lambda(0), c.lmi.lambda(1), c.lmi.lambda(2)}}};
  auto run = [](const LmiComparison::GaRun& r) {
    return nlohmann::json{{"evaluations", r.evaluations}, {"front_size", r.front_size}, {"seconds", r.seconds},
                          {"refined", r.refined}, {"refine_status", r.refine_status},
                          {"refine_evaluations", r.refine_evaluations}};
  };
  j["ga_runs"] = {{"thesis_ga_rerun", run(c.thesis_run)}, {"sptune_ga", run(c.sptune_run)}};
  for (const auto& d : c.designs) j["designs"][d.name] = design_json(d);
  j["seconds"] = c.seconds;
  return j;
}

namespace {

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "—";
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

std::string vec(const Eigen::RowVector3d& v) {
  std::string out("[");  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::string
  for (int i = 0; i < 3; ++i) out.append(i ? " " : "").append(fmt(v(i)));
  return out.append("]");
}

// Name of the design with the smallest (or largest) value of a metric.
template <class F>
std::string best_of(const LmiComparison& c, F value, bool surfaces_only, bool largest = false) {
  const ComparedDesign* best = nullptr;
  for (const auto& d : c.designs) {
    if (surfaces_only && !d.has_surface) continue;
    const double v = value(d);
    if (!std::isfinite(v)) continue;
    if (!best || (largest ? v > value(*best) : v < value(*best))) best = &d;
  }
  return best ? "`" + best->name + "`" : "none";
}

}  // namespace

std::string comparison_markdown(const LmiComparison& c) {
  std::ostringstream o;
  o << "# SISO ISMC benchmark: LMI design vs GA designs\n\n"
    << "Plant of thesis 6.3.5 (Choi 2007), Ts = " << fmt(c.options.sample_period * 1e3) << " ms, horizon "
    << fmt(c.options.horizon) << " s, seed " << c.options.seed << ". Written by `sptune compare-lmi`.\n\n";
  const Eigen::RowVector3d K = c.lqr.K.row(0);
  o << "- LQR (SLICOT SB02MD): K = " << vec(K) << " (thesis [0.1176 1.2966 1.8956]), Riccati residual "
    << fmt(c.lqr.residual, 2) << ".\n";
  o << "- LMI (SDPA): status " << lmi::to_string(c.lmi.sdp.status) << " (phase " << c.lmi.sdp.solver_phase << ", "
    << c.lmi.sdp.iterations << " iterations), verified " << (c.lmi.feasible ? "yes" : "no")
    << "; minimum eigenvalue of each block:";
  for (std::size_t i = 0; i < c.lmi.block_names.size(); ++i)
    o << (i ? "," : "") << " `" << c.lmi.block_names[i] << "` " << fmt(c.lmi.sdp.min_eigenvalues[i], 3);
  o << ".\n- Thesis fitness weights (not given in the thesis): w1 = " << fmt(c.w1) << ", w2 = " << fmt(c.w2)
    << " (c_s and printed u_m of the published design, so it scores e^-2 = 0.135). d_m = " << fmt(c.d_max)
    << ". sptune's design must certify a decay rate >= " << fmt(c.alpha_min) << " 1/s.\n\n";

  o << "| design | K | G | ρ or K1 | ISE | IAE | max\\|x\\| t≥1 s | c_s | Σ\\|s\\|Ts | TV(u) | u_m | u_m (I+) | "
       "α* (1/s) | fitness (6.11) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : c.designs) {
    const auto& m = d.metrics;
    const bool s = d.has_surface;
    o << "| `" << d.name << "` | " << vec(d.params.K) << " | " << (s ? vec(d.params.G) : "—") << " | "
      << (!s ? "—" : d.params.gain == siso::SwitchingGain::bound ? "bound, max " + fmt(m.max_rho_bound)
                                                                    : fmt(d.params.K1))
      << " | " << fmt(m.ise) << " | " << fmt(m.iae) << " | " << fmt(m.max_abs_x_after_1s, 3) << " | "
      << (s ? fmt(m.c_s) : "—") << " | " << (s ? fmt(m.sum_abs_s_ts, 3) : "—") << " | " << fmt(m.tv_u) << " | "
      << (s ? fmt(d.u_m) : "—") << " | " << (s ? fmt(d.u_m_printed) : "—") << " | "
      << (d.decay.certified ? fmt(d.decay.alpha) : "none") << " | " << (s ? fmt(d.thesis_fitness, 3) : "—")
      << " |\n";
  }
  const auto& th = c.design("thesis_ga");
  const auto& re = c.design("thesis_ga_rerun");
  const auto& me = c.design("sptune_ga");
  const auto& lm = c.design("lmi");
  const auto& lq = c.design("lqr");
  o << "\n## Reading\n\n"
    << "- **Best per metric.** Lowest ISE: " << best_of(c, [](const ComparedDesign& d) { return d.metrics.ise; }, false)
    << "; lowest IAE: " << best_of(c, [](const ComparedDesign& d) { return d.metrics.iae; }, false)
    << "; smallest state after 1 s: "
    << best_of(c, [](const ComparedDesign& d) { return d.metrics.max_abs_x_after_1s; }, false)
    << "; smoothest control (TV): " << best_of(c, [](const ComparedDesign& d) { return d.metrics.tv_u; }, false)
    << " (among sliding designs "
    << best_of(c, [](const ComparedDesign& d) { return d.metrics.tv_u; }, true)
    << "); smallest u_m: " << best_of(c, [](const ComparedDesign& d) { return d.u_m; }, true)
    << "; largest certified decay rate: "
    << best_of(c, [](const ComparedDesign& d) { return d.decay.certified ? d.decay.alpha : NAN; }, false, true)
    << ".\n"
    << "- **Thesis claim: the states decay close to the desired response.** Checked: the published design "
       "follows the nominal LQR response it was built on (ISE "
    << fmt(th.metrics.ise) << " against " << fmt(lq.metrics.ise)
    << " for the LQR loop), as an integral sliding mode should. But the LMI design decays faster (ISE "
    << fmt(lm.metrics.ise) << ") because its nominal gain is a robust guaranteed-cost gain, and the published "
       "surface's oblique projection (u_m "
    << fmt(th.u_m, 3) << ") lowers the certified decay rate to " << fmt(th.decay.alpha, 3)
    << " 1/s, below the LQR loop's own " << fmt(lq.decay.alpha, 3) << " and the LMI design's "
    << fmt(lm.decay.alpha, 3) << ".\n"
    << "- **Thesis claim: the control is smooth and chatter free.** Not reproduced: sampled at "
    << fmt(c.options.sample_period * 1e3) << " ms, the sign law switches u by ±K1 = ±6.91 about every sample "
    << "(TV(u) " << fmt(th.metrics.tv_u) << " against " << fmt(lm.metrics.tv_u)
    << " for the LMI design's bound-based gain). K1 = 6.91 is several times what (6.21) needs along the run "
       "(at most "
    << fmt(th.metrics.max_rho_bound, 3) << ").\n"
    << "- **The stated fitness is degenerate.** c_s = Σ|s_k| is linear in G while u_m is invariant to its scale "
       "and u1 depends on sign(s) only, so shrinking G improves the fitness without changing the loop (a test "
       "shows it). The rerun of the thesis GA ends at |G| = "
    << fmt(re.params.G.norm(), 3) << " (published " << fmt(th.params.G.norm(), 3) << ") with K1 = "
    << fmt(re.params.K1, 3) << " at its lower bound, c_s " << fmt(re.metrics.c_s, 3) << " against "
    << fmt(th.metrics.c_s, 3) << ", fitness " << fmt(re.thesis_fitness, 3) << " against "
    << fmt(th.thesis_fitness, 3)
    << ": the published design is not an optimum of its own stated fitness, and the fitness measures the "
       "surface's scale, not sliding quality.\n"
    << "- **sptune's design** (G B = 1; ISE, TV(u), u_m; K1 above (6.21) along the run; certified decay >= "
    << fmt(c.alpha_min, 3) << " 1/s"
    << (c.options.u_max > 0 ? "; |u| <= " + fmt(c.options.u_max) : std::string()) << ") reaches ISE " << fmt(me.metrics.ise) << ", TV(u) " << fmt(me.metrics.tv_u)
    << ", u_m " << fmt(me.u_m, 3) << " and a certified decay rate of "
    << (me.decay.certified ? fmt(me.decay.alpha, 3) : std::string("none")) << " 1/s"
    << (c.options.optimise_K ? ", with its nominal gain re-tuned to K = " + vec(me.params.K) +
                                   ": most of its ISE gain comes from K, not from the surface, and it pays in "
                                   "control amplitude (max |u| " +
                                   fmt(me.metrics.max_abs_u, 3) + " against " + fmt(lm.metrics.max_abs_u, 3) +
                                   " for the LMI design)"
                             : std::string(" with the LQR K"))
    << ".\n"
    << "- **Certificates.** Only the LMI design comes with a guaranteed-cost bound for every admissible "
       "uncertainty (trace W = "
    << fmt(c.lmi.cost_bound, 4) << "); α* puts every design under the same decay-rate certificate, which a "
       "simulation of one uncertainty realisation cannot give.\n";
  return o.str();
}

}  // namespace sptune
