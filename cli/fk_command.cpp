// `sptune fk [REQUEST] [--scenario FILE] [--method nr|nn|hybrid] [--net FILE]`:
// leg lengths -> pose by damped Newton-Raphson (nr, from "start", default the
// home pose), by a trained network (nn), or by Newton-Raphson from the
// network's estimate (hybrid; no start needed). REQUEST is
// {"lengths":[6], "start":[6]}. Prints converged, status, iterations, residual and, when
// converged, the pose. Otherwise there is no "pose" (a reader must not take
// the start pose of a stalled solve for an answer): "last_iterate" and a
// message instead, and exit 1.
#include "cli/cli_input.hpp"
#include "cli/commands.hpp"
#include "cli/fk_request.hpp"
#include "lib/model/platform.hpp"
#include "lib/nn/fk_network.hpp"

namespace sptune::cli {
namespace {

struct FkArgs {
  std::string request;
  std::string scenario;
  std::string method = "nr";
  std::string net;
};

void run_fk(const FkArgs& a, GlobalOptions& global) {
  const ScenarioSpec s = load_scenario_input(a.scenario, "platform", global.quiet).spec;
  const Platform platform = Platform::from_spec(s.platform, s.payload);
  std::string source;
  const nlohmann::json doc = read_json_input(a.request, source);
  std::optional<FkNetwork> net;
  if (!a.net.empty()) {
    net = load_fk_network_file(a.net);
    net->check_platform(platform, a.net);
  }
  const FkAnswer answer = solve_fk_request(platform, doc, source, a.method, net ? &*net : nullptr, a.net);
  print_json(answer.out);
  if (!answer.converged) global.exit_status = 1;
}

}  // namespace

void add_fk_command(CLI::App& app, GlobalOptions& global) {
  auto* cmd = app.add_subcommand("fk", "forward kinematics: leg lengths (JSON) -> pose");
  auto a = std::make_shared<FkArgs>();
  cmd->add_option("request", a->request, "JSON {\"lengths\":[6], \"start\":[6]} (default: stdin)");
  cmd->add_option("-s,--scenario", a->scenario, "scenario JSON (default: the embedded thesis platform)");
  cmd->add_option("--method", a->method, "nr (Newton-Raphson) | nn (network) | hybrid (network, then Newton-Raphson)")
      ->check(CLI::IsMember({"nr", "nn", "hybrid"}));
  cmd->add_option("--net", a->net, "trained network file (sptune fk-train) for nn and hybrid");
  cmd->callback([a, &global] { run_fk(*a, global); });
}

}  // namespace sptune::cli
