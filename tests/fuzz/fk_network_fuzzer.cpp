// A forward-kinematics network file as `fk --net` and a scenario's
// `measurement.network` read it: the document, the network, the check against
// the thesis platform, and one estimate at the home pose's leg lengths.
#include "lib/config/json_file.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/nn/fk_network.hpp"
#include "lib/nn/network_forward_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/fuzz/only_input_errors.hpp"
#include "tests/fuzz/thesis_platform.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Platform& platform = fuzz::thesis_platform();
  return fuzz::only_input_errors([&] {
    const std::string source = "fuzz-network.json";
    const FkNetwork net = load_fk_network(parse_json_text(fuzz::as_text(data, size), source), JsonPath{source, ""});
    net.check_platform(platform, source);
    MlpWorkspace ws(net.mlp());
    LegKinematics scratch;
    (void)network_forward_kinematics(platform, net, FkMethod::hybrid, leg_lengths(platform, platform.home_pose()),
                                     FkOptions{}, scratch, ws);
  });
}
