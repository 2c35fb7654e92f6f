// A controller file or a gains.json as `simulate -c` and `export` read it:
// the document, the controller spec (gains: its controller), the normalised
// parameters and the controller built on the thesis platform.
#include "cli/simulation_runner.hpp"
#include "lib/config/json_file.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "optim/gains_file.hpp"
#include "tests/fuzz/only_input_errors.hpp"
#include "tests/fuzz/thesis_platform.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Platform& platform = fuzz::thesis_platform();
  return fuzz::only_input_errors([&] {
    const std::string source = "fuzz-controller.json";
    const nlohmann::json doc = parse_json_text(fuzz::as_text(data, size), source);
    if (is_gains_document(doc)) (void)load_gains(doc, source);  // the export path
    JsonPath at;
    const ControllerSpec spec = cli::load_controller_document(doc, source, at);
    (void)normalized_parameters(spec, at);
    (void)make_controller(spec, platform, at);
  });
}
