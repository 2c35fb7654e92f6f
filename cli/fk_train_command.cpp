// `sptune fk-train [SCENARIO] --layers 25,35 --samples N --out net.json`:
// trains a forward-kinematics network for the scenario's platform (thesis
// section 3.5.2) and writes it as JSON. Prints the training summary: test
// errors on a held-out set drawn separately inside the workspace, wall time.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "lib/config/json_saver.hpp"
#include "lib/nn/fk_training.hpp"

namespace sptune::cli {
namespace {

struct FkTrainArgs {
  std::string scenario;
  std::string out;
  FkTrainingOptions options;
  int seed = 1;
  int threads = 0;
  bool progress = false;
};

void run_fk_train(FkTrainArgs& a, GlobalOptions& global) {
  const ScenarioInput in = load_scenario_input(a.scenario, "platform", global.quiet);
  const Platform platform = Platform::from_spec(in.spec.platform, in.spec.payload);
  FkTrainingOptions o = a.options;
  o.seed = static_cast<std::uint64_t>(a.seed);
  o.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.validate();
  const bool show = !global.quiet && (a.progress || ::isatty(2));
  const auto t0 = std::chrono::steady_clock::now();
  if (show) {
    o.progress = [&](int evaluations, double mse) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\revaluation %d/%d  training MSE %.3e  ETA %.0f s   ", evaluations, o.max_evaluations, mse,
                   elapsed / evaluations * (o.max_evaluations - evaluations));
      std::fflush(stderr);
    };
  }
  const FkNetwork net = train_fk_network(platform, o);
  if (show) std::fprintf(stderr, "\n");
  save_fk_network_file(net, a.out);
  nlohmann::json out;
  out["file"] = a.out;
  out["layers"] = net.mlp().layer_sizes();
  out["parameters"] = net.mlp().parameter_count();
  out["platform_hash"] = net.platform_hash();
  out["training"] = save_value(*net.training());
  print_json(out);
}

}  // namespace

void add_fk_train_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("fk-train", "train a forward-kinematics network (legs -> pose) for a platform");
  auto a = std::make_shared<FkTrainArgs>();
  cmd->add_option("scenario", a->scenario, "scenario JSON whose platform to train for (default: the thesis platform)");
  cmd->add_option("-o,--out", a->out, "network file to write (JSON)")->required();
  cmd->add_option("--layers", a->options.hidden, "hidden layer sizes, e.g. 25,35")->delimiter(',');
  cmd->add_option("--samples", a->options.samples, "training poses");
  cmd->add_option("--test-samples", a->options.test_samples, "held-out poses (drawn separately in the workspace)");
  cmd->add_option("--sampling", a->options.sampling, "uniform | latin_hypercube");
  cmd->add_option("--widen", a->options.widen, "training box = workspace widened by this fraction of its span per side");
  cmd->add_option("--trainer", a->options.trainer,
                  "lbfgs (NLopt's L-BFGS) | lm (Levenberg-Marquardt, Ceres: dense normal equations, as the thesis trained)");
  cmd->add_option("--evaluations", a->options.max_evaluations,
                  "L-BFGS loss+gradient evaluations, or Levenberg-Marquardt iterations (one Jacobian each)");
  cmd->add_option("--memory", a->options.memory, "L-BFGS correction pairs");
  cmd->add_option("--seed", a->seed, "seed of the data and the initial weights")->check(CLI::Range(0, 2147483647));
  cmd->add_option("-t,--threads", a->threads, "threads (0 = all cores; the result is the same for any)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--progress", a->progress, "show the progress line even when stderr is not a terminal");
  cmd->callback([a, &global] { run_fk_train(*a, global); });
}

}  // namespace sptune::cli
