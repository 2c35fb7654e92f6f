// `sptune verify [GAINS_OR_SCENARIO]`: Monte-Carlo robustness of one
// controller under the scenario's `uncertainty` section (docs/verify.md).
// Writes verify.json, samples.csv, run.json, worst-sample.json (a scenario
// `sptune simulate` reruns exactly) with its traces, and SVG plots.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/progress_line.hpp"
#include "cli/mpi_run.hpp"
#include "cli/run_folder.hpp"
#include "cli/simulation_runner.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/input_error.hpp"
#include "lib/config/json_file.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/config/name_choice.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/version.hpp"
#include "optim/integrator_choice.hpp"
#include "optim/design_report.hpp"
#include "optim/objective_catalogue.hpp"
#include "optim/verify/verification_report.hpp"
#include "optim/verify/verification_settings.hpp"

namespace sptune::cli {
namespace {

struct VerifyArgs {
  std::string input, scenario, controller, uncertainty, out;
  bool certify = false;
  std::optional<long> samples;
  std::optional<int> delay;
  std::uint64_t seed = 1;
  int threads = 0;
  bool no_sensitivity = false;
  bool progress = false;
  bool mpi = false;
  bool allow_other_scenario = false;
};

bool is_gains_file(const nlohmann::json& doc) {
  // A gains.json of `sptune design` (a scenario has neither key).
  return doc.is_object() && doc.contains("controller") && (doc.contains("scenario_hash") || doc.contains("objectives_per_case"));
}

struct VerifyInput {
  ScenarioSpec spec;
  std::string source;
  ControllerSpec controller;
  std::string controller_source;
};

VerifyInput load_input(const VerifyArgs& a, bool quiet) {
  VerifyInput in;
  JsonPath controller_at;
  const nlohmann::json doc = a.input.empty() ? nlohmann::json() : read_json_file(a.input);  // read once
  if (is_gains_file(doc)) {
    const nlohmann::json& gains = doc;
    if (!a.controller.empty()) throw InputError("--controller", "the input " + a.input + " already is a gains file");
    if (a.scenario.empty()) {
      // The gains of a design run on the embedded default scenario verify on it.
      const ScenarioSpec designed = embedded_scenario("design");
      if (gains.value("scenario", "") != designed.name)
        throw InputError(a.input, "designed on scenario \"" + gains.value("scenario", "") +
                                      "\": give that scenario (with an \"uncertainty\" section) with --scenario FILE");
      in.spec = designed;
      in.source = embedded_scenario_source("design");
    } else {
      auto s = load_scenario_input(a.scenario, "verify", quiet);
      in.spec = std::move(s.spec);
      in.source = std::move(s.source);
    }
    const GainsFile loaded = load_gains(gains, a.input);
    check_gains_against_scenario(loaded, a.input, in.spec, in.source, {a.allow_other_scenario, quiet});
    controller_at = JsonPath{a.input, "/controller"};
    in.controller = loaded.controller;
    in.controller_source = a.input;
  } else {
    if (!a.scenario.empty())
      throw InputError("--scenario", "give the scenario as the argument; --scenario goes with a gains file");
    if (a.input.empty()) {
      in.spec = embedded_scenario("verify");
      in.source = embedded_scenario_source("verify");
    } else {
      in.spec = load_scenario(doc, a.input);
      in.source = a.input;
      (void)check_scenario_input(in.spec, in.source, quiet);  // what `validate` checks
    }
    in.controller = choose_controller(in.spec, in.source, a.controller, controller_at, {a.allow_other_scenario, quiet});
    in.controller_source = a.controller.empty() ? in.source + " (controller)" : a.controller;
  }
  return in;
}

std::string slug(const std::string& label) {
  std::string s;
  for (char ch : label) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') s += ch;
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

void plot_verification(const std::filesystem::path& dir, const VerificationProblem& p, const VerificationResult& r,
                       bool quiet) {
  if (!gnuplot_available()) return;
  const std::string head = "set terminal svg size 800,560 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                           "set datafile separator ','\nset grid\n";
  const std::string csv = (dir / "samples.csv").string();
  const auto labels = p.metric_labels();
  const std::size_t d = p.parameter_names().size();
  const std::string status_col = std::to_string(3 + d + labels.size()), failed_col = std::to_string(4 + d + labels.size());
  std::string error;
  auto render = [&](const std::string& script, const std::string& name) {
    if (!render_svg(script, dir / name, error) && !quiet) std::cerr << "sptune: warning: " << name << ": " << error << "\n";
  };
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const SampleStatistics& s = r.statistics[i];
    if (s.count < 2) continue;
    double lo = s.max;
    const double hi = s.max;
    for (const SampleRecord& x : r.samples)
      if (std::isfinite(x.metrics[i]) && x.finished()) lo = std::min(lo, x.metrics[i]);
    // Spreads over decades (a bimodal robustness result) are binned in log10.
    const bool log = lo > 0.0 && hi > 100.0 * lo;
    const auto t = [&](double v) { return log ? std::log10(v) : v; };
    const double width = hi > lo ? (t(hi) - t(lo)) / 30.0 : std::max(std::abs(hi), 1e-300) * 1e-3;
    char buf[256];
    std::snprintf(buf, sizeof buf, "w = %.17g\nlo = %.17g\np95 = %.17g\nset boxwidth w absolute\n", width, t(lo),
                  t(s.p95));
    const std::string c = std::to_string(3 + d + i);
    const std::string value = log ? "log10(column(" + c + "))" : "column(" + c + ")";
    const std::string axis = log ? "log10 " + labels[i] : labels[i];
    const std::string script =
        head + buf + "set title '" + labels[i] + ": " + std::to_string(s.count) +
        " completed samples'\nset xlabel '" + axis + "'\nset ylabel 'samples'\nset style fill solid 0.5\n"
        "set arrow from p95, graph 0 to p95, graph 1 nohead lc rgb 'red' lw 2\n"
        "set label 'P95' at p95, graph 0.95 offset 0.5,0 tc rgb 'red'\n"
        // Unfinished samples weigh 0 (an undefined point would split the smoothing into pieces).
        "ok(c) = strcol(" + status_col + ") eq 'completed'\n"
        "plot '" + csv + "' every ::1 using (ok(0) ? lo + w * (floor((" + value +
        " - lo) / w) + 0.5) : lo + 0.5 * w):(ok(0) ? 1.0 : 0.0) smooth freq with boxes notitle\n";
    render(script, "histogram-" + slug(labels[i]) + ".svg");
  }
  for (std::size_t j = 0; j < d; ++j) {
    const std::string x = std::to_string(3 + j), y = std::to_string(3 + d);
    const std::string& name = p.parameter_names()[j];
    const std::string script =
        head + "set title 'failures against " + name + " (" + std::to_string(r.failures) + " of " +
        std::to_string(r.samples.size()) + " samples failed)'\nset xlabel '" + name + "'\nset ylabel '" + labels[0] +
        "'\nset key outside bottom center horizontal\nplot '" + csv + "' every ::1 using " + x + ":($" + failed_col +
        "==0?$" + y + ":1/0) with points pt 7 ps 0.5 lc rgb '#3060c0' title 'passed', '" + csv + "' every ::1 using " + x +
        ":($" + failed_col + "==1?($" + y + ">0?$" + y + ":0):1/0) with points pt 2 ps 1.2 lc rgb 'red' title 'failed'\n";
    render(script, "failure-" + name + ".svg");
  }
  if (!r.sensitivity.empty()) {
    std::string data = "$S << EOD\n";
    for (const GainSensitivity& g : r.sensitivity) {
      data += "\"" + g.gain + "\"";
      for (double e : g.elasticity) {
        char buf[40];
        std::snprintf(buf, sizeof buf, " %.6g", std::isfinite(e) ? e : 0.0);
        data += buf;
      }
      data += "\n";
    }
    data += "EOD\n";
    std::string plot = "plot ";
    for (std::size_t i = 0; i < labels.size(); ++i)
      plot += (i ? ", $S using " : "$S using ") + std::to_string(i + 2) + (i ? "" : ":xtic(1)") + " title '" +
              labels[i] + "'";
    const std::string script = "set terminal svg size 900,560 dynamic font 'sans,11' noenhanced\nset output '@OUT@'\n"
                               "set grid ytics\n" + data +
                               "set title 'gain sensitivity: elasticity d ln J / d ln gain (step " +
                               std::to_string(r.step) + ")'\nset style data histograms\nset style histogram clustered\n"
                               "set style fill solid 0.7\nset key outside bottom center horizontal\n" + plot + "\n";
    render(script, "sensitivity.svg");
  }
}

void run_verify(const VerifyArgs& a, GlobalOptions& global) {
  VerifyInput in = load_input(a, global.quiet);
  // "auto" is decided once, on the nominal scenario, for every sample.
  const std::optional<IntegratorChoice> auto_choice =
      resolve_auto_integrator(in.spec, in.source, in.controller, a.seed, a.threads);
  if (auto_choice && !global.quiet) std::cerr << "sptune: " << integrator_choice_summary(*auto_choice) << "\n";
  VerificationOverrides overrides{a.samples, a.delay, std::nullopt, a.uncertainty};
  if (!a.uncertainty.empty()) overrides.uncertainty = read_json_file(a.uncertainty);
  JsonPath u_at;
  const UncertaintySpec u = verification_uncertainty(in.spec, in.source, overrides, u_at);
  const auto cases = case_indices(in.spec, u.cases, u_at.key("cases"), "the scenario has no cases to verify");
  const VerificationProblem problem(in.spec, in.source, u, cases, in.controller);
  const MpiRun mpi(a.mpi, a.threads, global.quiet);
  if (mpi.worker()) return mpi.serve(problem);  // rank 0 writes everything
  const auto evaluator = mpi.evaluator();        // releases the workers however this ends
  // Batches big enough to keep every worker busy (the results do not depend on the batch size).
  const std::size_t batch = 50 * static_cast<std::size_t>(std::max(1, mpi.ranks() - 1));
  mpi.describe(std::min<std::size_t>(batch, static_cast<std::size_t>(u.samples)));
  const auto dir = prepare_run_folder(a.out, "verify", in.spec.name);

  ProgressLine progress(!global.quiet);  // --progress is kept for older scripts
  VerifyOptions opt;
  opt.samples = u.samples;
  opt.seed = a.seed;
  opt.threads = a.threads;
  opt.evaluator = evaluator.get();
  opt.batch = batch;
  opt.sensitivity = !a.no_sensitivity;
  opt.on_progress = [&](long done, long total) {
    progress.update(done, total, "sample " + std::to_string(done) + "/" + std::to_string(total));
  };
  const VerificationResult r = run_verification(problem, opt);
  progress.finish();

  // The worst sample as a scenario, rerun here for its traces (and to check it reruns).
  const SampleRecord& worst = r.samples[r.worst];
  const ScenarioSpec worst_spec = problem.sample_scenario(worst.values);
  ScenarioSpec worst_named = worst_spec;
  worst_named.name = in.spec.name + "-worst-sample";
  worst_named.description = "Sample " + std::to_string(r.worst) + " of `sptune verify` (seed " + std::to_string(a.seed) +
                            ") of " + in.spec.name + ": rerun with `sptune simulate worst-sample.json --seed " +
                            std::to_string(worst.seed) + "`.";
  write_file_atomically(dir / "worst-sample.json", save_value(worst_named).dump(2) + "\n");
  std::vector<TraceRecorder> traces;
  for (const CaseSpec& c : worst_spec.cases) {
    const double ts = c.sample_period.value_or(in.spec.simulation.sample_period);
    traces.emplace_back(plot_trace_options(c.horizon.value_or(in.spec.simulation.horizon), ts));
  }
  ClosedLoopSimulator sim;
  const SampleOutcome again = problem.run_sample(worst.values, worst.seed, sim, &traces);
  for (std::size_t k = 0; k < traces.size(); ++k) {
    const std::string name = "worst-" + worst_spec.cases[k].name;
    traces[k].write_csv(dir / ("trace-" + name + ".csv"));
    plot_trace(dir / ("trace-" + name + ".csv"), dir, name, global.quiet);
  }

  const VerifyContext ctx{in.spec.name, in.source, in.controller_source, kVersion, a.seed, "worst-sample.json"};
  nlohmann::json report = verification_json(problem, r, ctx);
  write_file_atomically(dir / "samples.csv", samples_csv(problem, r));
  write_file_atomically(dir / "verify.json", report.dump(2) + "\n");
  nlohmann::json run = {{"sptune_version", kVersion},
                              {"command", "verify"},
                              {"threads", a.threads},
                              {"samples", u.samples},
                              {"wall_seconds", r.wall_seconds},
                              {"worst_sample_rerun_metrics", again.metrics},
                              {"worst_sample_rerun_identical", again.metrics == worst.metrics}};
  if (auto_choice)
    run["integrator_choice"] = integrator_choice_json(*auto_choice);
  if (a.certify) {
    // The nominal scenario's cases, as `simulate --certify` checks them.
    const PreparedScenario nominal = prepare_scenario(in.spec, in.source);
    const IntegratorSpec& used = in.spec.simulation.integrator;
    if (used.method == IntegratorMethod::rk4) {
      const FixedStepCertificate c =
          certify_simulations(nominal, in.controller, {.seed = a.seed, .checked = used, .threads = a.threads});
      run["fixed_step_certificate"] = certificate_json(c);
      if (!global.quiet) std::cerr << "sptune: " << certificate_summary(c) << "\n";
    } else {
      run["fixed_step_certificate"] = skipped_certificate_json(used.method);
    }
  }
  write_file_atomically(dir / "run.json", run.dump(2) + "\n");
  plot_verification(dir, problem, r, global.quiet);
  write_run_report(dir, global.quiet);

  const auto labels = problem.metric_labels();
  // A percentile needs enough finished samples to lie between two of them:
  // P95 at least 20, P99 at least 100; fewer print "-" (verify.json keeps the numbers and the count).
  auto cell = [](double v, bool shown) {
    char buf[32];
    if (!shown || !std::isfinite(v)) return std::string("-");
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  std::printf("%-34s %-8s %8s %12s %12s %12s %12s %12s %12s\n", "metric (finished samples)", "unit", "n", "nominal",
              "mean", "P50", "P95", "P99", "max");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const SampleStatistics& s = r.statistics[i];
    const double nominal = i < r.nominal_metrics.size() ? r.nominal_metrics[i] : NAN;
    std::printf("%-34s %-8s %8ld %12s %12s %12s %12s %12s %12s\n", labels[i].c_str(),
                std::string(metric_unit(problem.metrics()[i])).c_str(), s.count, cell(nominal, true).c_str(),
                cell(s.mean, s.count > 0).c_str(), cell(s.p50, s.count > 0).c_str(), cell(s.p95, s.count >= 20).c_str(),
                cell(s.p99, s.count >= 100).c_str(), cell(s.max, s.count > 0).c_str());
  }
  std::printf("failures: %ld of %d samples, estimate %.4g, 95%% interval [%.4g, %.4g] (Clopper-Pearson)\n", r.failures,
              u.samples, static_cast<double>(r.failures) / u.samples, r.failure_interval[0], r.failure_interval[1]);
  std::printf("worst sample %zu (%s): sptune simulate %s --seed %llu\n", r.worst, r.worst_reason.c_str(),
              (dir / "worst-sample.json").string().c_str(), static_cast<unsigned long long>(worst.seed));
  if (!r.sensitivity.empty()) {
    std::printf("gain sensitivity (elasticity, step %.3g):", r.step);
    for (const GainSensitivity& g : r.sensitivity) std::printf("  %s %.3g", g.gain.c_str(), g.rank_key);
    std::printf("\n");
  }
  if (u.target_failure_probability && r.failure_interval[1] > *u.target_failure_probability && !global.quiet)
    std::cerr << "sptune: warning: the failure probability's 95 % upper bound, " << r.failure_interval[1]
              << ", exceeds the scenario's target_failure_probability " << *u.target_failure_probability << "\n";
  if (!global.quiet) std::cerr << "sptune: wrote " << dir.string() << " (verify.json, samples.csv, worst-sample.json, report.html)\n";
}

}  // namespace

void add_verify_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("verify", "Monte-Carlo robustness and gain sensitivity of one controller");
  auto a = std::make_shared<VerifyArgs>();
  cmd->add_option("input", a->input,
                  "gains.json of a design run, or a scenario with an uncertainty section (default: embedded "
                  "thesis/verify_task_ismc)");
  cmd->add_option("--scenario", a->scenario, "with a gains file: the scenario to verify on (default: the one it was designed on)");
  cmd->add_option("-c,--controller", a->controller, "with a scenario: controller or gains JSON instead of its own");
  cmd->add_option("--uncertainty", a->uncertainty, "uncertainty JSON instead of the scenario's section");
  cmd->add_option("-n,--samples", a->samples, "Monte-Carlo samples (overrides the uncertainty section)");
  cmd->add_option("--delay", a->delay, "computation delay of every sample, in control samples (replaces any distribution)");
  cmd->add_option("--seed", a->seed, "seed of the draws, disturbances and sensor noise");
  cmd->add_option("-j,--threads", a->threads, "worker threads (0 = all cores); results do not depend on it");
  cmd->add_option("-o,--out", a->out, "output folder (default runs/<time>-verify-<name>)");
  cmd->add_flag("--no-sensitivity", a->no_sensitivity, "skip the gain sensitivity");
  cmd->add_flag("--allow-other-scenario", a->allow_other_scenario,
                "no warning when a gains file was designed on another scenario (another platform is still refused)");
  cmd->add_flag("--certify", a->certify,
                "also re-simulate the nominal cases with tight CVODE and report the RK4 deviation in run.json");
  cmd->add_flag("--progress", a->progress, "accepted for older scripts: progress shows unless -q (plain lines when "
                                          "stderr is not a terminal)");
  cmd->add_flag("--mpi", a->mpi, "under mpirun: rank 0 runs the verification, the other ranks evaluate samples");
  cmd->callback([a, &global] { run_verify(*a, global); });
}

}  // namespace sptune::cli
