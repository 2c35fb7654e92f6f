// A `sptune fk` request on the thesis platform, solved as the command does:
// by Newton-Raphson (`--method nr`), and by the committed 25-35 network alone
// and with Newton-Raphson after it (`nn`, `hybrid`). The first byte chooses.
#include "cli/fk_request.hpp"
#include "lib/config/json_file.hpp"
#include "lib/nn/fk_network.hpp"
#include "lib/scenario/embedded_scenarios.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/fuzz/only_input_errors.hpp"
#include "tests/fuzz/thesis_platform.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Platform& platform = fuzz::thesis_platform();
  static const std::string net_source = "scenarios/thesis/fk/fk_network_25_35.json";
  static const FkNetwork net = [&] {
    FkNetwork n = load_fk_network(parse_json_text(embedded_scenario_text("thesis/fk/fk_network_25_35"), net_source),
                                  JsonPath{net_source, ""});
    n.check_platform(platform, net_source);
    return n;
  }();
  if (size == 0) return 0;
  const char* methods[] = {"nr", "nn", "hybrid"};
  const char* method = methods[data[0] % 3];
  return fuzz::only_input_errors([&] {
    const std::string source = "<stdin>";
    const nlohmann::json request = parse_json_text(fuzz::as_text(data + 1, size - 1), source);
    (void)cli::solve_fk_request(platform, request, source, method, method[1] == 'r' ? nullptr : &net, net_source);
  });
}
