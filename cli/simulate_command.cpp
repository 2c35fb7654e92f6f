// `sptune simulate [SCENARIO] [--controller FILE] [--case NAME] --out DIR`:
// closed-loop simulation of a scenario's cases. Writes metrics.json, the
// trace CSV and SVG plots (with gnuplot), and with --control-log each
// sample's controller input and output; exit 1 when a case did not finish.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/gnuplot_svg.hpp"
#include "cli/run_folder.hpp"
#include "cli/simulation_runner.hpp"
#include "lib/config/atomic_file.hpp"
#include "lib/config/did_you_mean.hpp"
#include "lib/config/input_error.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "lib/version.hpp"
#include "optim/integrator_choice.hpp"

namespace sptune::cli {
namespace {

struct SimulateArgs {
  std::string scenario, controller, case_name, out;
  std::uint64_t seed = 1;
  std::optional<double> ts, horizon;
  std::string integrator;
  bool certify = false;
  bool allow_other_scenario = false;
  bool control_log = false;
};

void run_simulate(const SimulateArgs& a, GlobalOptions& global) {
  auto [spec, source] = load_scenario_input(a.scenario, "simulate", global.quiet);
  JsonPath controller_at;  // chosen before the overrides: a gains file is checked against the scenario as loaded
  const ControllerSpec controller =
      choose_controller(spec, source, a.controller, controller_at, {a.allow_other_scenario, global.quiet});
  if (a.ts) spec.simulation.sample_period = *a.ts;
  if (a.horizon) spec.simulation.horizon = *a.horizon;
  if (!a.integrator.empty()) {
    const auto method = enum_from_name<IntegratorMethod>(a.integrator);
    if (!method)
      throw InputError("--integrator", unknown_name_message("value", a.integrator, enum_name_list<IntegratorMethod>()));
    spec.simulation.integrator.method = *method;
  }
  if (a.ts || a.horizon)
    for (auto& c : spec.cases) {
      if (a.ts) c.sample_period = *a.ts;
      if (a.horizon) c.horizon = *a.horizon;
    }
  spec.simulation.validate();
  PreparedScenario prepared = prepare_scenario(spec, source);
  (void)make_controller(controller, prepared.nominal, controller_at);  // bad parameters fail before any run
  const auto cases = choose_cases(prepared, a.case_name, source);
  std::vector<std::size_t> indices;
  for (const PreparedCase* c : cases) indices.push_back(static_cast<std::size_t>(c - prepared.cases.data()));
  const auto dir = prepare_run_folder(a.out, "simulate", spec.name);
  const std::optional<IntegratorChoice> auto_choice = resolve_auto_integrator(prepared, indices, controller, a.seed, 0);
  if (auto_choice) std::cout << integrator_choice_summary(*auto_choice) << "\n";

  nlohmann::json record = {{"sptune_version", kVersion},
                           {"scenario", spec.name},
                           {"scenario_source", source},
                           {"controller", {{"type", controller.type},
                                           {"params", normalized_parameters(controller, controller_at)}}},
                           {"seed", a.seed},
                           {"cases", nlohmann::json::array()}};
  ClosedLoopSimulator sim;
  std::vector<SimMetrics> metrics;  // of each case, for the certificate
  bool all_ok = true;
  for (const PreparedCase* c : cases) {
    const std::size_t index = static_cast<std::size_t>(c - prepared.cases.data());
    auto ctrl = make_controller(controller, prepared.nominal, controller_at);
    TraceRecorder trace(plot_trace_options(c->options.horizon, c->options.sample_period));
    ControlLog control_log;
    const SimSummary r = sim.run(c->setup(prepared.nominal), *ctrl, case_seed(a.seed, index), &trace,
                                 a.control_log ? &control_log : nullptr);
    all_ok = all_ok && r.ok();
    metrics.push_back(r.metrics);
    const std::string trace_name = cases.size() == 1 ? "trace.csv" : "trace-" + c->name + ".csv";
    trace.write_csv(dir / trace_name);
    nlohmann::json entry = summary_json(c->name, r);
    entry["trace"] = trace_name;
    entry["case_seed"] = case_seed(a.seed, index);
    if (a.control_log) {
      const std::string log_name = cases.size() == 1 ? "control.csv" : "control-" + c->name + ".csv";
      control_log.write_csv(dir / log_name, {"sptune control log: the controller's inputs and outputs per sample",
                                             "scenario " + spec.name + ", case " + c->name + ", controller " +
                                                 controller.type + ", measurement " +
                                                 std::string(enum_name(c->options.measurement.mode))});
      entry["control_log"] = log_name;
      entry["controller_seed"] = control_log.controller_seed();
    }
    print_summary_line(c->name, r);
    if (const auto hint = stability_hint(controller, *c, r, controller_at)) {
      std::cout << "                 " << *hint << "\n";
      entry["stability_hint"] = *hint;
    }
    record["cases"].push_back(entry);
    plot_trace(dir / trace_name, dir, c->name, global.quiet);
  }
  if (auto_choice)
    record["integrator_choice"] = integrator_choice_json(*auto_choice);
  if (a.certify) {
    const IntegratorSpec& used = prepared.cases[indices.front()].options.integrator;
    if (used.method == IntegratorMethod::rk4) {
      // The runs above are the fixed-step side (unless one did not finish).
      const FixedStepCertificate c =
          certify_simulations(prepared, controller,
                              {.cases = indices, .seed = a.seed, .checked = used, .fixed_step = all_ok ? &metrics : nullptr});
      record["fixed_step_certificate"] = certificate_json(c);
      std::cout << certificate_summary(c) << "\n";
      if (!c.passed && !global.quiet)
        std::cerr << "sptune: warning: the fixed-step metrics deviate from tight CVODE by more than "
                  << 100 * c.threshold << " %\n";
    } else {
      record["fixed_step_certificate"] = skipped_certificate_json(used.method);
    }
  }
  write_file_atomically(dir / "metrics.json", record.dump(2) + "\n");
  if (!global.quiet) std::cerr << "sptune: wrote " << (dir / "metrics.json").string() << "\n";
  if (!all_ok) global.exit_status = 1;
}

}  // namespace

void add_simulate_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("simulate", "closed-loop simulation of a scenario's cases");
  auto a = std::make_shared<SimulateArgs>();
  cmd->add_option("scenario", a->scenario, "scenario JSON (default: embedded ch5_fast, 200 kg, task-space ISMC)");
  cmd->add_option("-c,--controller", a->controller, "controller JSON {\"type\":..., \"params\":{...}}");
  cmd->add_option("--case", a->case_name, "run only this case");
  cmd->add_option("-o,--out", a->out, "output folder (default runs/<time>-simulate-<name>)");
  cmd->add_option("--seed", a->seed, "seed of disturbances and sensor noise");
  cmd->add_option("--ts", a->ts, "controller sample period Ts, s (overrides the scenario)");
  cmd->add_option("--horizon", a->horizon, "simulated time, s (overrides the scenario)");
  cmd->add_option("--integrator", a->integrator, "rk4 | cvode_adams | cvode_bdf | arkode_erk | auto (overrides the scenario)");
  cmd->add_flag("--certify", a->certify, "re-simulate with tight CVODE and report how far the RK4 metrics are");
  cmd->add_flag("--control-log", a->control_log,
                "also write every sample's controller input and output (control.csv), to replay through the "
                "controller runtime (docs/deployment.md)");
  cmd->add_flag("--allow-other-scenario", a->allow_other_scenario,
                "no warning when a gains file was designed on another scenario (another platform is still refused)");
  cmd->callback([a, &global] { run_simulate(*a, global); });
}

}  // namespace sptune::cli
