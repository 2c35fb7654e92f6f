// ch3-fk — thesis 3.5, Tables 3.3 and 3.4, and Fig. 5.4: forward kinematics
// by a trained network beside Newton-Raphson. The thesis' nine network sizes
// trained on one data set (test MSE, training time); the seven test paths
// (max position and angle error, time per estimate) for Newton-Raphson warm
// and cold, the network, and the network refined by Newton-Raphson; the
// hybrid from a cold start on random workspace poses; and the closed loop
// of ch5_fast with the pose from leg lengths by `legs` and `legs_hybrid`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "lib/model/leg_kinematics.hpp"
#include "lib/model/pose_error_stats.hpp"
#include "lib/model/random_stream.hpp"
#include "lib/nn/fk_training.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "optim/studies/figure_format.hpp"
#include "optim/studies/fk_test_paths.hpp"
#include "optim/simulation_batch.hpp"
#include "optim/studies/study_plot.hpp"
#include "optim/studies/study_registry.hpp"
#include "optim/studies/thesis_presets.hpp"

namespace sptune {
namespace {

// The network faster than Newton-Raphson on each of Table 3.4's seven paths,
// warm-started (from the previous pose) and cold (from home, as the thesis:
// the main comparisons).
std::vector<ClaimComparison> nn_faster_rules() {
  std::vector<ClaimComparison> rules;
  for (int p = 1; p <= 7; ++p)
    for (const char* start : {"warm", "cold"}) {
      const std::string n = std::to_string(p), cold = std::string(start) == "cold" ? "cold_" : "";
      rules.push_back({.what = "path " + n + ": faster than Newton-Raphson started " +
                               (cold.empty() ? "from the previous pose" : "from home"),
                       .lhs = "nn_ms_" + n, .relation = Relation::less, .rhs = "nr_" + cold + "ms_" + n,
                       .main = !cold.empty()});
    }
  return rules;
}

struct NetworkSize {
  std::vector<int> hidden;
  double thesis_mse, thesis_seconds;  // Table 3.3
};

const std::vector<NetworkSize> kSizes = {
    {{10}, 1.38e-5, 1.58e3},         {{15}, 1.64e-6, 2.49e3},         {{40}, 9.1e-7, 8.5e3},
    {{10, 10}, 2.90e-6, 3.1e3},      {{15, 15}, 5.89e-7, 3.5e3},      {{15, 25}, 2.90e-7, 1.19e4},
    {{17, 35}, 6.25e-8, 2.06e4},     {{25, 35}, 3.64e-9, 2.89e4},     {{30, 35}, 2.35e-7, 4.38e4},
};

// Table 3.4: numerical max error 1, 2; NN max error 1, 2 (mm, mrad); average time numerical, NN (ms).
struct PathFigures {
  double nr_pos, nr_ang, nn_pos, nn_ang, nr_ms, nn_ms;
};
const PathFigures kPathFigures[7] = {
    {0, 0, 0.12, 0.15, 15.2, 9.4},   {5.8, 32.5, 0.53, 0.38, 20.5, 10.6}, {0, 0, 1.4, 0.9, 18, 9.8},
    {0, 0, 1.1, 0.9, 20, 11.6},      {5.6, 31.6, 1.1, 0.9, 20, 11.8},     {0, 0, 1.2, 1.0, 19.1, 11.8},
    {5.4, 31.4, 0.086, 0.052, 21.8, 11.0},
};

std::string size_label(const std::vector<int>& hidden) {
  std::string s;
  for (int h : hidden) s += std::to_string(h) + "-";
  return s + "6";
}
std::string size_id(const std::vector<int>& hidden) {
  std::string s;
  for (int h : hidden) s += (s.empty() ? "" : "_") + std::to_string(h);
  return s;
}

const char* kMseWhy =
    "The thesis does not say in which units its MSE is (MATLAB's mse of trainlm, probably on its normalised "
    "targets); sptune's is the mean over the six outputs of the squared error in m² and rad² on the held-out set. "
    "Only the order of the sizes could compare, and it agrees only in part: bigger networks do better in both, but "
    "sptune's 40-6 beats the 10-10-6 and 15-15-6 networks and its 30-35-6 beats 25-35-6, where the thesis found "
    "the three-layer networks better and 30-35-6 worse than 25-35-6.";
const char* kTimeWhy =
    "The thesis trained with MATLAB's trainlm on a PC of the time the work was done (2007-2011); sptune trains each size with the same fixed L-BFGS "
    "budget in C++ on 2 cores. The time is not a measure of the same work.";
const char* kNnWhy =
    "Different trajectories (the thesis does not print (3.11)-(3.13); scenarios/thesis/fk/ch3_test_paths.json are "
    "sptune's), a different training method and budget (L-BFGS, a minute, with a fitted linear skip path), and "
    "the network's error depends on where in the workspace a path runs.";
const char* kNrWhy =
    "sptune's Newton-Raphson is damped, uses the analytic Jacobian and iterates to a 1e-12 m residual, so where it "
    "converges its error is round-off; the thesis' 5.4-5.8 mm with pitch suggests fsolve stopped early.";
const char* kMsWhy =
    "The thesis' times are MATLAB on a PC of 2007-2011 (milliseconds); sptune's are compiled C++ on one core of this "
    "machine (microseconds).";

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct MethodErrors {
  PoseErrorStats errors;
  int failures = 0;          // no pose (Newton-Raphson did not converge)
  int max_iterations = 0;
  double micros = 0.0;       // per estimate
};

// One method over a path's poses: errors, then the time per estimate over
// enough repetitions to last `min_seconds`.
template <class Estimate>
MethodErrors run_method(const std::vector<Vec6>& poses, const std::vector<Vec6>& legs, double min_seconds,
                        Estimate&& estimate) {
  MethodErrors m;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Vec6 pose;
    int iterations = 0;
    if (!estimate(k, legs[k], pose, iterations)) {
      ++m.failures;
      continue;
    }
    m.max_iterations = std::max(m.max_iterations, iterations);
    m.errors.add(pose - poses[k]);
  }
  long n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double elapsed = 0.0;
  volatile double sink = 0.0;
  do {
    for (std::size_t k = 0; k < poses.size(); ++k) {
      Vec6 pose;
      int iterations = 0;
      estimate(k, legs[k], pose, iterations);
      sink = sink + pose(0);
    }
    n += static_cast<long>(poses.size());
    elapsed = seconds_since(t0);
  } while (elapsed < min_seconds);
  m.micros = elapsed / static_cast<double>(n) * 1e6;
  return m;
}

StudyResult run(const StudyContext& ctx) {
  StudyResult result;
  const ScenarioSpec platform_spec = thesis_scenario("thesis/platform");
  const Platform platform = Platform::from_spec(platform_spec.platform);
  const int threads = ctx.threads > 0 ? ctx.threads : 2;

  // --- Table 3.3: the thesis' sizes on one data set and budget ---
  FkTrainingOptions base;
  base.seed = ctx.seed;
  base.threads = threads;
  if (ctx.quick) {
    base.samples = 400;
    base.test_samples = 200;
    base.max_evaluations = 60;
  }
  StudyTable sizes{"Table 3.3: network sizes, one data set (" + std::to_string(base.samples) + " poses, " +
                       std::to_string(base.max_evaluations) + " L-BFGS evaluations each)",
                   {"network", "parameters", "test MSE (m², rad²)", "max position error (mm)",
                    "max angle error (mrad)", "training time (s)", "thesis MSE", "thesis time (s)"},
                   {}};
  const Vec6 ws_lo = platform.workspace().lower, ws_hi = platform.workspace().upper;
  std::uint64_t test_state = ctx.seed ^ 0x5eedf00dULL;
  const FkDataSet held_out =
      sample_fk_data(platform, ws_lo, ws_hi, ctx.quick ? 500 : 20000, "uniform", RandomStream::splitmix64(test_state));
  nlohmann::json size_details = nlohmann::json::array();
  for (const NetworkSize& s : kSizes) {
    ctx.say("training " + size_label(s.hidden));
    FkTrainingOptions o = base;
    o.hidden = s.hidden;
    const FkNetwork net = train_fk_network(platform, o);
    const FkErrors e = fk_network_errors(net, held_out);
    const double mse = e.physical_mse, secs = net.training()->seconds;
    const std::string id = size_id(s.hidden);
    result.measured["mse_" + id] = mse;
    result.measured["seconds_" + id] = secs;
    sizes.rows.push_back({size_label(s.hidden), std::to_string(net.mlp().parameter_count()), sig(mse),
                          sig(e.max_position_error * 1e3), sig(e.max_angle_error * 1e3), sig(secs), sig(s.thesis_mse),
                          sig(s.thesis_seconds)});
    size_details.push_back({{"network", size_label(s.hidden)}, {"mse", mse}, {"max_position_error", e.max_position_error},
                            {"max_angle_error", e.max_angle_error}, {"evaluations", net.training()->evaluations}});
  }
  result.tables.push_back(sizes);
  result.details["sizes"] = size_details;

  // --- The network of the rest of the study: 25-35-6 trained four times longer ---
  ctx.say("training 25-35-6 for the test paths");
  FkTrainingOptions chosen = base;
  chosen.hidden = {25, 35};
  chosen.max_evaluations = 4 * base.max_evaluations;
  const auto net = std::make_shared<const FkNetwork>(train_fk_network(platform, chosen));
  save_fk_network_file(*net, ctx.dir / "fk-network-25-35.json");
  result.files.push_back("fk-network-25-35.json");
  const FkErrors chosen_errors = fk_network_errors(*net, held_out);
  result.measured["chosen_max_position_error"] = chosen_errors.max_position_error;
  result.measured["chosen_max_angle_error"] = chosen_errors.max_angle_error;
  result.details["chosen_network"] = {{"evaluations", net->training()->evaluations},
                                      {"seconds", net->training()->seconds},
                                      {"held_out_poses", held_out.poses.cols()},
                                      {"max_position_error", chosen_errors.max_position_error},
                                      {"max_angle_error", chosen_errors.max_angle_error},
                                      {"rms_position_error", chosen_errors.rms_position_error},
                                      {"rms_angle_error", chosen_errors.rms_angle_error}};

  // --- Table 3.4: the seven test paths ---
  const FkTestPaths paths = thesis_fk_test_paths();
  const int n_path = ctx.quick ? 50 : paths.samples;
  const double min_seconds = ctx.quick ? 0.0 : 0.05;
  FkOptions newton;  // the library's defaults: 50 iterations, 1e-12 m
  StudyTable t34{"Table 3.4: the seven test paths, " + std::to_string(n_path) +
                     " poses each: max error (mm, mrad), failures, µs per estimate",
                 {"path", "NR warm", "NR cold (home)", "network", "hybrid (max iterations)", "µs NR warm",
                  "µs NR cold", "µs network", "µs hybrid"},
                 {}};
  auto cell = [](const MethodErrors& m) {
    return sig(m.errors.max_position * 1e3) + " / " + sig(m.errors.max_angle * 1e3) + (m.failures ? " (" + std::to_string(m.failures) + " failed)" : "");
  };
  double nn_min = 1e300, nn_max = 0.0, nn_min_angle = 1e300, nn_max_angle = 0.0, nr_pitch = 0.0, nr_flat = 0.0;
  nlohmann::json path_details = nlohmann::json::array();
  for (std::size_t p = 0; p < paths.paths.size(); ++p) {
    const FkTestPath& path = paths.paths[p];
    std::vector<Vec6> poses, legs;
    for (int k = 0; k < n_path; ++k) {
      poses.push_back(path.pose(static_cast<double>(k) / (n_path - 1)));
      legs.push_back(leg_lengths(platform, poses.back()));
    }
    LegKinematics scratch;
    MlpWorkspace ws(net->mlp());
    Vec6 warm = platform.home_pose();
    const MethodErrors nr_warm = run_method(poses, legs, min_seconds, [&](std::size_t k, const Vec6& q, Vec6& out, int& it) {
      if (k == 0) warm = platform.home_pose();
      const FkResult r = solve_forward_kinematics(platform, q, warm, newton, scratch);
      it = r.iterations;
      if (!r.ok()) return false;
      warm = out = r.pose;
      return true;
    });
    const MethodErrors nr_cold = run_method(poses, legs, min_seconds, [&](std::size_t, const Vec6& q, Vec6& out, int& it) {
      const FkResult r = solve_forward_kinematics(platform, q, platform.home_pose(), newton, scratch);
      it = r.iterations;
      out = r.pose;
      return r.ok();
    });
    auto by_network = [&](FkMethod method) {
      return run_method(poses, legs, min_seconds, [&, method](std::size_t, const Vec6& q, Vec6& out, int& it) {
        const NetworkFkResult r = network_forward_kinematics(platform, *net, method, q, newton, scratch, ws);
        it = r.fk.iterations;
        out = r.fk.pose;
        return r.ok();
      });
    };
    const MethodErrors nn = by_network(FkMethod::network), hybrid = by_network(FkMethod::hybrid);
    const std::string n = std::to_string(p + 1);
    result.measured["nn_pos_" + n] = nn.errors.max_position * 1e3;
    result.measured["nn_ang_" + n] = nn.errors.max_angle * 1e3;
    result.measured["nr_pos_" + n] = nr_warm.errors.max_position * 1e3;
    result.measured["nr_ang_" + n] = nr_warm.errors.max_angle * 1e3;
    result.measured["nr_ms_" + n] = nr_warm.micros * 1e-3;
    result.measured["nn_ms_" + n] = nn.micros * 1e-3;
    result.measured["nr_cold_ms_" + n] = nr_cold.micros * 1e-3;
    t34.rows.push_back({path.name, cell(nr_warm), cell(nr_cold), cell(nn),
                        cell(hybrid) + " (" + std::to_string(hybrid.max_iterations) + ")", sig(nr_warm.micros),
                        sig(nr_cold.micros), sig(nn.micros), sig(hybrid.micros)});
    nn_min = std::min(nn_min, nn.errors.max_position);
    nn_max = std::max(nn_max, nn.errors.max_position);
    nn_min_angle = std::min(nn_min_angle, nn.errors.max_angle);
    nn_max_angle = std::max(nn_max_angle, nn.errors.max_angle);
    const double nr_err = nr_warm.failures ? 1e300 : nr_warm.errors.max_position;
    (path.pitches() ? nr_pitch : nr_flat) = std::max(path.pitches() ? nr_pitch : nr_flat, nr_err);
    path_details.push_back({{"path", path.name},
                            {"nr_warm", {nr_warm.errors.max_position, nr_warm.errors.max_angle, nr_warm.failures, nr_warm.max_iterations}},
                            {"nr_cold", {nr_cold.errors.max_position, nr_cold.errors.max_angle, nr_cold.failures, nr_cold.max_iterations}},
                            {"network", {nn.errors.max_position, nn.errors.max_angle}},
                            {"hybrid", {hybrid.errors.max_position, hybrid.errors.max_angle, hybrid.failures, hybrid.max_iterations}}});
  }
  result.tables.push_back(t34);
  result.details["paths"] = path_details;
  // Decided by the claims' comparisons.
  result.measured["nn_max_position_mm"] = nn_max * 1e3;
  result.measured["nn_min_position_mm"] = nn_min * 1e3;
  result.measured["nn_max_angle_mrad"] = nn_max_angle * 1e3;
  result.measured["nn_min_angle_mrad"] = nn_min_angle * 1e3;
  result.measured["nr_max_position_mm.pitch"] = nr_pitch * 1e3;
  result.measured["nr_max_position_mm.no_pitch"] = nr_flat * 1e3;
  result.verdicts["nn_uniform"] = {"", "network max error over the seven paths: position " + sig(nn_min * 1e3) +
                                           " to " + sig(nn_max * 1e3) + " mm, angle " + sig(nn_min_angle * 1e3) +
                                           " to " + sig(nn_max_angle * 1e3) + " mrad"};
  result.verdicts["nr_worse_with_pitch"] = {
      "", "warm-started Newton-Raphson, max position error: paths with pitch " +
              (nr_pitch >= 1e300 ? std::string("failed") : sig(nr_pitch * 1e3) + " mm") + ", without " +
              (nr_flat >= 1e300 ? std::string("failed") : sig(nr_flat * 1e3) + " mm")};
  result.verdicts["nn_faster"] = {"", "time per estimate on each path: see Table 3.4's columns"};

  // --- The hybrid from a cold start on random workspace poses ---
  const int n_random = ctx.quick ? 1000 : 100000;
  std::uint64_t random_state = ctx.seed ^ 0xc01d57a27ULL;
  const FkDataSet random = sample_fk_data(platform, ws_lo, ws_hi, n_random, "uniform", RandomStream::splitmix64(random_state));
  FkOptions two = newton;
  two.max_iterations = 2;
  two.tolerance = 1e-10;  // metres of leg residual; the pose error is checked against 1e-9 below
  int hybrid_ok = 0, home_ok = 0, home_right = 0, hybrid_max_it = 0;
  double hybrid_pos = 0.0, hybrid_ang = 0.0;
  {
    LegKinematics scratch;
    MlpWorkspace ws(net->mlp());
    for (int k = 0; k < n_random; ++k) {
      const Vec6 truth = random.poses.col(k), q = random.legs.col(k);
      const NetworkFkResult h = network_forward_kinematics(platform, *net, FkMethod::hybrid, q, two, scratch, ws);
      // Two steps from the network, then one more check of the error: converged within 2 iterations.
      const Vec6 e = h.fk.pose - truth;
      const double ep = e.head<3>().cwiseAbs().maxCoeff(), ea = e.tail<3>().cwiseAbs().maxCoeff();
      if (h.ok() && ep <= 1e-9 && ea <= 1e-9) ++hybrid_ok;
      hybrid_pos = std::max(hybrid_pos, ep);
      hybrid_ang = std::max(hybrid_ang, ea);
      hybrid_max_it = std::max(hybrid_max_it, h.fk.iterations);
      const FkResult r = solve_forward_kinematics(platform, q, platform.home_pose(), newton, scratch);
      if (r.ok()) {
        ++home_ok;
        if ((r.pose - truth).cwiseAbs().maxCoeff() <= 1e-9) ++home_right;
      }
    }
  }
  result.measured["hybrid_cold_success"] = 100.0 * hybrid_ok / n_random;
  result.measured["newton_from_home_success"] = 100.0 * home_right / n_random;
  result.details["random_poses"] = {{"poses", n_random},
                                    {"hybrid_within_1e-9_in_2_iterations", hybrid_ok},
                                    {"hybrid_max_position_error", hybrid_pos},
                                    {"hybrid_max_angle_error", hybrid_ang},
                                    {"hybrid_max_iterations", hybrid_max_it},
                                    {"newton_from_home_converged", home_ok},
                                    {"newton_from_home_right_pose", home_right}};
  result.tables.push_back(
      {"Cold start on " + std::to_string(n_random) + " random workspace poses",
       {"method", "right pose within 1e-9 m / 1e-9 rad", "max position error (m)", "max angle error (rad)"},
       {{"hybrid (network + at most 2 Newton steps)", sig(100.0 * hybrid_ok / n_random, 6) + " %", sig(hybrid_pos),
         sig(hybrid_ang)},
        {"Newton-Raphson from home (≤ 50 iterations)", sig(100.0 * home_right / n_random, 6) + " % (" +
                                                          sig(100.0 * home_ok / n_random, 6) + " % converged)",
         "", ""}}});
  result.verdicts["hybrid_cold"] = {
      "", std::to_string(hybrid_ok) + " of " + std::to_string(n_random) +
              " poses within 1e-9 in at most 2 Newton steps from the network (max error " + sig(hybrid_pos) + " m, " +
              sig(hybrid_ang) + " rad); Newton-Raphson from home found the right pose for " +
              std::to_string(home_right)};

  // --- Fig. 5.4: the closed loop with the pose from leg lengths ---
  ctx.say("closed loop ch5_fast: ideal, legs, legs_hybrid");
  struct LoopCase {
    std::string label;
    MeasurementMode mode;
    double noise;
  };
  const std::vector<LoopCase> loops = {{"ideal", MeasurementMode::ideal, 0.0},
                                       {"legs", MeasurementMode::legs, 0.0},
                                       {"legs_hybrid", MeasurementMode::legs_hybrid, 0.0},
                                       {"legs_noise", MeasurementMode::legs, 1e-6},
                                       {"legs_hybrid_noise", MeasurementMode::legs_hybrid, 1e-6}};
  std::vector<PreparedScenario> prepared;
  prepared.reserve(loops.size());
  for (const LoopCase& l : loops) {
    ScenarioSpec spec = thesis_scenario("thesis/ch5_fast_loaded");
    spec.simulation.measurement.mode = l.mode;
    spec.simulation.measurement.noise_std = l.noise;
    if (l.mode == MeasurementMode::legs_hybrid) {
      spec.simulation.measurement.network = (ctx.dir / "fk-network-25-35.json").string();
      spec.simulation.measurement.fk_network = net;
    }
    prepared.push_back(prepare_scenario(spec, "<ch3-fk " + l.label + ">"));
  }
  std::vector<SimulationJob> jobs;
  const ScenarioSpec loaded = thesis_scenario("thesis/ch5_fast_loaded");
  for (const PreparedScenario& p : prepared) {
    SimulationJob j;
    j.scenario = &p;
    j.controller = *loaded.controller;
    j.seed = case_seed(ctx.seed, 0);
    j.trace = TraceOptions{odd_decimation(50000, 1000)};
    j.horizon = ctx.quick ? 0.3 : 0.0;
    jobs.push_back(j);
  }
  const auto outcomes = run_simulations(jobs, ctx.threads);
  StudyTable loop{"Fig. 5.4: ch5_fast with 200 kg + friction + 50 N, task ISMC, pose from leg lengths",
                  {"measurement", "leg noise (µm)", "max |e| x (µm)", "max |e| y (µm)", "max |e| z (µm)",
                   "max |e| α (µrad)", "max |e| β (µrad)", "max |e| γ (µrad)", "max estimation error (µm, µrad)",
                   "Newton iterations per sample", "fallbacks"},
                  {}};
  nlohmann::json loop_details = nlohmann::json::array();
  std::ostringstream est;
  est.precision(9);
  est << "t,ex_legs,ealpha_legs,ex_hybrid,ealpha_hybrid\n";
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const SimMetrics& m = outcomes[i].summary.metrics;
    const auto& s = m.sensing;
    loop.rows.push_back(
        {loops[i].label, sig(loops[i].noise * 1e6), sig(m.max_abs_error[0] * 1e6), sig(m.max_abs_error[1] * 1e6),
         sig(m.max_abs_error[2] * 1e6), sig(m.max_abs_error[3] * 1e6), sig(m.max_abs_error[4] * 1e6),
         sig(m.max_abs_error[5] * 1e6),
         s ? sig(s->max_position_error * 1e6) + " / " + sig(s->max_angle_error * 1e6) : "-",
         s ? sig(static_cast<double>(s->newton_iterations) / std::max(1, s->estimates)) : "-",
         s ? std::to_string(s->fallbacks) : "-"});
    nlohmann::json d = {{"label", loops[i].label}, {"status", to_string(outcomes[i].summary.status)},
                        {"max_abs_error", m.max_abs_error.values}};
    if (s) d["sensing"] = {{"max_position_error", s->max_position_error}, {"max_angle_error", s->max_angle_error},
                           {"newton_iterations", s->newton_iterations}, {"estimates", s->estimates},
                           {"fallbacks", s->fallbacks}};
    loop_details.push_back(d);
  }
  const auto& legs_rows = outcomes[1].trace->rows();
  const auto& hybrid_rows = outcomes[2].trace->rows();
  for (std::size_t k = 0; k < std::min(legs_rows.size(), hybrid_rows.size()); ++k)
    est << legs_rows[k].t << "," << legs_rows[k].estimate(0) - legs_rows[k].pose(0) << ","
        << legs_rows[k].estimate(3) - legs_rows[k].pose(3) << "," << hybrid_rows[k].estimate(0) - hybrid_rows[k].pose(0)
        << "," << hybrid_rows[k].estimate(3) - hybrid_rows[k].pose(3) << "\n";
  ctx.write(result, "estimation-error.csv", est.str());
  result.tables.push_back(loop);
  result.details["closed_loop"] = loop_details;

  // legs_hybrid against legs (the same rate estimation by differences) and
  // against ideal measurement (true pose and rate).
  auto max_difference = [](const SimMetrics& a, const SimMetrics& b) {
    double worst = 0.0;
    for (int d = 0; d < 6; ++d) worst = std::max(worst, std::abs(a.max_abs_error[d] - b.max_abs_error[d]));
    return worst;
  };
  auto max_error = [](const SimMetrics& a) {
    return *std::max_element(a.max_abs_error.values.begin(), a.max_abs_error.values.end());
  };
  const SimMetrics &ideal = outcomes[0].summary.metrics, &by_legs = outcomes[1].summary.metrics,
                   &hyb = outcomes[2].summary.metrics, &legs_noisy = outcomes[3].summary.metrics,
                   &hyb_noisy = outcomes[4].summary.metrics;
  const double vs_legs = std::max(max_difference(hyb, by_legs), max_difference(hyb_noisy, legs_noisy));
  const double vs_ideal = max_difference(hyb, ideal);
  const double noise_effect = max_difference(hyb_noisy, hyb);
  double worst_ratio = 0.0;  // of legs_hybrid's max error to ideal measurement's, over the six coordinates
  for (int d = 0; d < 6; ++d) worst_ratio = std::max(worst_ratio, hyb.max_abs_error[d] / ideal.max_abs_error[d]);
  result.measured["legs_hybrid.worst_error_ratio_to_ideal"] = worst_ratio;
  result.measured["legs_hybrid.difference_from_legs"] = vs_legs;
  result.measured["legs.max_error"] = max_error(by_legs);
  result.measured["legs_hybrid.difference_from_ideal"] = vs_ideal;
  result.measured["legs_hybrid.effect_of_1um_noise"] = noise_effect;
  result.measured["legs_hybrid.fallbacks"] =
      hyb.sensing && hyb_noisy.sensing ? static_cast<double>(hyb.sensing->fallbacks + hyb_noisy.sensing->fallbacks)
                                       : std::nan("");
  result.verdicts["legs_hybrid_like_ideal"] = {
      "", "max |e| with legs_hybrid differs from legs (warm Newton-Raphson) by at most " + sig(vs_legs * 1e6) +
              " µm/µrad, from ideal measurement by " + sig(vs_ideal * 1e6) + " µm/µrad (without noise; at most " +
              sig(worst_ratio) + " times ideal's error in one coordinate), while 1 µm of "
              "leg noise changes it by " + sig(noise_effect * 1e6) + " µm/µrad; fallbacks " +
              (hyb.sensing ? std::to_string(hyb.sensing->fallbacks) : "-") + " and " +
              (hyb_noisy.sensing ? std::to_string(hyb_noisy.sensing->fallbacks) : "-")};

  PlotSpec fig{"estimation error of the loop's pose, x (thesis Fig. 5.4 a, c)", "t (s)", "m", {}};
  fig.series = {{ctx.dir / "estimation-error.csv", "1", "(abs($2)+1e-18)", "legs (Newton-Raphson, warm)"},
                {ctx.dir / "estimation-error.csv", "1", "(abs($4)+1e-18)", "legs_hybrid"}};
  fig.log_y = true;
  ctx.render(result, "estimation-error-x.svg", plot_script(fig));
  PlotSpec figa{"estimation error of the loop's pose, roll (thesis Fig. 5.4 b, d)", "t (s)", "rad", {}};
  figa.series = {{ctx.dir / "estimation-error.csv", "1", "(abs($3)+1e-18)", "legs (Newton-Raphson, warm)"},
                 {ctx.dir / "estimation-error.csv", "1", "(abs($5)+1e-18)", "legs_hybrid"}};
  figa.log_y = true;
  ctx.render(result, "estimation-error-alpha.svg", plot_script(figa));
  return result;
}

std::vector<ThesisFigure> figures() {
  std::vector<ThesisFigure> f;
  for (const NetworkSize& s : kSizes) {
    const std::string id = size_id(s.hidden), label = size_label(s.hidden);
    f.push_back({"mse_" + id, "test MSE, " + label, "Table 3.3", s.thesis_mse, "(m², rad²)", kMseWhy});
    f.push_back({"seconds_" + id, "training time, " + label, "Table 3.3", s.thesis_seconds, "s", kTimeWhy});
  }
  for (int p = 0; p < 7; ++p) {
    const std::string n = std::to_string(p + 1);
    const PathFigures& t = kPathFigures[p];
    f.push_back({"nr_pos_" + n, "path " + n + ", Newton-Raphson max position error", "Table 3.4", t.nr_pos, "mm", kNrWhy});
    f.push_back({"nr_ang_" + n, "path " + n + ", Newton-Raphson max angle error", "Table 3.4", t.nr_ang, "mrad", kNrWhy});
    f.push_back({"nn_pos_" + n, "path " + n + ", network max position error", "Table 3.4", t.nn_pos, "mm", kNnWhy});
    f.push_back({"nn_ang_" + n, "path " + n + ", network max angle error", "Table 3.4", t.nn_ang, "mrad", kNnWhy});
    f.push_back({"nr_ms_" + n, "path " + n + ", Newton-Raphson time per estimate", "Table 3.4", t.nr_ms, "ms", kMsWhy});
    f.push_back({"nn_ms_" + n, "path " + n + ", network time per estimate", "Table 3.4", t.nn_ms, "ms", kMsWhy});
  }
  return f;
}

}  // namespace

StudyDefinition ch3_fk_study() {
  return {
      .name = "ch3-fk",
      .section = "3.5, Tables 3.3 and 3.4; Fig. 5.4",
      .title = "Forward kinematics: a trained network beside Newton-Raphson, alone and in cascade",
      .conditions =
          "Thesis platform (Table 3.1), workspace of Table 3.2. Networks 6-hidden-6 with tanh hidden layers, a "
          "linear output and a fitted linear skip path (docs/neural_fk.md), trained by NLopt's L-BFGS on 6000 "
          "Latin-hypercube poses in the workspace widened by 5 % of its span per side, each size with the same "
          "budget (`sptune fk-train` defaults); errors on 20 000 held-out uniform poses inside the workspace. The "
          "25-35-6 network is then trained four times longer and used on the seven paths of "
          "`scenarios/thesis/fk/ch3_test_paths.json` (sptune's; the thesis does not print (3.11)-(3.13)), on 10^5 "
          "random workspace poses from a cold start, and in the loop: `thesis/ch5_fast_loaded` (task ISMC, "
          "200 kg + friction + 50 N, Ts = 0.1 ms) with the pose from leg lengths by `legs` (Newton-Raphson warm "
          "from the last estimate) and `legs_hybrid`, without and with 1 µm leg noise. Times are wall-clock on "
          "this machine, so this study's record differs from run to run in its time columns.",
      .figures = figures(),
      .claims = {{"nn_uniform", "3.5.2 text", "The trained network gives more or less a constant estimation error for all trajectories.",
                  "The network's error depends on where a path runs: paths reaching the corners of the workspace "
                  "(large radius, low z, large angles) see larger errors.",
                  {{.what = "more or less constant in position: the largest path error below 3 times the smallest",
                    .lhs = "nn_max_position_mm", .relation = Relation::less, .rhs = "nn_min_position_mm", .factor = 3.0},
                   {.what = "more or less constant in angle: the largest path error below 3 times the smallest",
                    .lhs = "nn_max_angle_mrad", .relation = Relation::less, .rhs = "nn_min_angle_mrad", .factor = 3.0}}},
                 {"nr_worse_with_pitch", "3.5.2 text, Table 3.4",
                  "Newton-Raphson has bigger errors on trajectories with pitching motion (2, 5, 7).",
                  "sptune's damped Newton-Raphson with the analytic Jacobian converges to a 1e-12 m residual on "
                  "every path, with or without pitch; the thesis' errors look like an early fsolve stop.",
                  {{.what = "bigger with pitch: more than 10 times the error of the paths without",
                    .lhs = "nr_max_position_mm.pitch", .relation = Relation::greater,
                    .rhs = "nr_max_position_mm.no_pitch", .factor = 10.0, .main = true},
                   {.what = "bigger: an error that shows, above 1 µm", .lhs = "nr_max_position_mm.pitch",
                    .relation = Relation::greater, .factor = 1e-3}}},
                 {"nn_faster", "3.5.2 text, Table 3.4", "The network takes less time per estimate than Newton-Raphson.",
                  "A warm-started Newton-Raphson needs one or two iterations on a smooth path; each is about as "
                  "costly as the 25-35-6 network's ~1300 multiply-adds, so against it the order depends on the machine "
                  "and its load (an earlier run on a busy machine had Newton-Raphson ahead). The thesis started every "
                  "solve from the same guess (6.5.2.2): against that cold start, which decides, the network is about "
                  "twice as fast.",
                  nn_faster_rules()},
                 {"hybrid_cold", "Fig. 5.4; 2.2.1 text (a cascade of network and numerical method is reported to give better solutions)",
                  "The network followed by Newton-Raphson gives the exact pose without a previous estimate.",
                  "The cascade reaches the exact pose from no previous estimate on every random workspace pose, but "
                  "Newton-Raphson from the home pose does too (with more iterations; Table 3.4 has the times), so "
                  "inside the workspace the cascade is not the better solution the cited text reports, only as "
                  "good.",
                  {{.what = "nearly always: the right pose on at least 99 % of random workspace poses",
                    .lhs = "hybrid_cold_success", .relation = Relation::greater_equal, .factor = 99.0},
                   {.what = "the exact pose: on every random workspace pose (100 %)", .lhs = "hybrid_cold_success",
                    .relation = Relation::greater_equal, .factor = 100.0},
                   {.what = "better solutions than the numerical method alone: right more often than Newton-Raphson "
                            "from home",
                    .lhs = "hybrid_cold_success", .relation = Relation::greater, .rhs = "newton_from_home_success"}}},
                 {"legs_hybrid_like_ideal", "Fig. 5.4",
                  "With the network-assisted estimate the loop tracks as with the true pose.",
                  "The hybrid's estimate equals warm Newton-Raphson's to round-off, so the loop's metrics are those of "
                  "`legs`. What remains against ideal measurement comes from the rates, which are differenced from "
                  "the estimated pose instead of measured; the chattering loop magnifies that into sub-micrometre "
                  "differences, several times ideal's tiny error in some coordinates (the table).",
                  {{.what = "as with the true pose: the difference from ideal measurement below a tenth of what 1 µm "
                            "of leg noise does",
                    .lhs = "legs_hybrid.difference_from_ideal", .relation = Relation::less_equal,
                    .rhs = "legs_hybrid.effect_of_1um_noise", .factor = 0.1, .main = true},
                   {.what = "as with the true pose in every coordinate: each max error within 25 % of ideal "
                            "measurement's",
                    .lhs = "legs_hybrid.worst_error_ratio_to_ideal", .relation = Relation::less_equal, .factor = 1.25},
                   {.what = "the estimate is warm Newton-Raphson's: loop errors within 1e-3 of legs' largest",
                    .lhs = "legs_hybrid.difference_from_legs", .relation = Relation::less_equal,
                    .rhs = "legs.max_error", .factor = 1e-3},
                   {.what = "no fallback to Newton-Raphson from the last pose", .lhs = "legs_hybrid.fallbacks",
                    .relation = Relation::less_equal, .factor = 0.0}}}},
      .run = run,
  };
}

}  // namespace sptune
