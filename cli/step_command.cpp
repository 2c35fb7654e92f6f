// `sptune step [SCENARIO] --dof z --size 0.01`: step response of one DOF
// from rest at home, under a scenario case's plant conditions (payload,
// friction, ...; default the first case) and controller. Prints overshoot,
// rise time, settling time and steady-state error as JSON.
#include <iostream>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/simulation_runner.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune::cli {
namespace {

struct StepArgs {
  std::string scenario, controller, case_name;
  std::string dof = "z";
  double size = 0.01;
  double filter = 0.0;
  double horizon = 1.0;
  std::optional<double> ts;
  std::uint64_t seed = 1;
  bool allow_other_scenario = false;
};

void run_step(const StepArgs& a, GlobalOptions& global) {
  auto [spec, source] = load_scenario_input(a.scenario, "simulate", global.quiet);
  JsonPath controller_at;  // chosen first: a gains file is checked against the scenario as loaded
  const ControllerSpec controller =
      choose_controller(spec, source, a.controller, controller_at, {a.allow_other_scenario, global.quiet});
  if (spec.cases.empty()) spec.cases.push_back(CaseSpec{.name = "no_load", .trajectory = {.type = "step"}});
  // The chosen case's conditions with a step trajectory instead of its own.
  std::size_t index = 0;
  if (!a.case_name.empty()) {
    const PreparedScenario all = prepare_scenario(spec, source);
    index = static_cast<std::size_t>(choose_cases(all, a.case_name, source).front() - all.cases.data());
  }
  CaseSpec c = spec.cases[index];
  c.trajectory = TrajectorySpec{};
  c.trajectory.type = "step";
  c.trajectory.dof = a.dof;
  c.trajectory.size = a.size;
  c.trajectory.filter_time_constant = a.filter;
  c.horizon = a.horizon;
  if (a.ts) c.sample_period = *a.ts;
  spec.simulation.metrics.step = StepAnalysisOptions{.dof = a.dof, .size = a.size};
  spec.simulation.metrics.settle_time = 0.0;
  const Platform nominal = Platform::from_spec(spec.platform);
  const PreparedCase prepared = prepare_case(spec, c, JsonPath{source, "/cases/" + std::to_string(index)});
  auto ctrl = make_controller(controller, nominal, controller_at);
  SimulationSetup setup = prepared.setup(nominal);
  setup.initial_pose = nominal.home_pose();
  ClosedLoopSimulator sim;
  const SimSummary r = sim.run(setup, *ctrl, case_seed(a.seed, index), nullptr);
  nlohmann::json out = {{"case", c.name},
                        {"controller", controller.type},
                        {"status", std::string(to_string(r.status))},
                        {"reason", r.reason},
                        {"step", r.metrics.step ? save_value(*r.metrics.step) : nlohmann::json()},
                        {"peak_force", r.metrics.effort.peak_force},
                        {"peak_force_unit", "N"}};
  // A peak at the force limit means the actuators saturated: the step metrics
  // are then those of the saturated loop, not of the control law.
  if (prepared.force_limit) {
    const bool saturated = r.metrics.effort.peak_force >= *prepared.force_limit * (1.0 - 1e-9);
    out["force_limit"] = *prepared.force_limit;
    out["saturated"] = saturated;
    if (saturated && !global.quiet)
      std::cerr << "sptune: note: the leg forces reached the actuator limit of " << *prepared.force_limit
                << " N: the actuators saturated, and the step response is that of the saturated loop\n";
  }
  if (const auto hint = stability_hint(controller, prepared, r, controller_at)) {
    out["stability_hint"] = *hint;
    if (!global.quiet) std::cerr << "sptune: note: " << *hint << "\n";
  }
  print_json(out);
  if (!r.ok()) global.exit_status = 1;
}

}  // namespace

void add_step_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("step", "step response of one DOF: overshoot, rise, settling, steady-state error");
  auto a = std::make_shared<StepArgs>();
  cmd->add_option("scenario", a->scenario, "scenario JSON (default: the embedded simulate scenario)");
  cmd->add_option("-c,--controller", a->controller, "controller JSON {\"type\":..., \"params\":{...}}");
  cmd->add_option("--case", a->case_name, "plant conditions of this case (default: the first)");
  cmd->add_option("--dof", a->dof, "x, y, z, alpha, beta or gamma")
      ->check(CLI::IsMember({"x", "y", "z", "alpha", "beta", "gamma"}));
  cmd->add_option("--size", a->size, "step size, m or rad")->check(CLI::Range(-0.5, 0.5));
  cmd->add_option("--filter", a->filter, "prefilter time constant, s (0 = ideal step)")->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--horizon", a->horizon, "simulated time, s")->check(CLI::Range(1e-3, 100.0));
  cmd->add_option("--ts", a->ts, "controller sample period, s");
  cmd->add_option("--seed", a->seed, "seed of disturbances and sensor noise");
  cmd->add_flag("--allow-other-scenario", a->allow_other_scenario,
                "no warning when a gains file was designed on another scenario (another platform is still refused)");
  cmd->callback([a, &global] { run_step(*a, global); });
}

}  // namespace sptune::cli
