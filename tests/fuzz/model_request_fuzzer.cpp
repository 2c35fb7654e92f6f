// A `sptune model` request on the thesis platform, read and evaluated as the
// command does.
#include "cli/model_request.hpp"
#include "lib/config/json_file.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/fuzz/only_input_errors.hpp"
#include "tests/fuzz/thesis_platform.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const ScenarioSpec& scenario = fuzz::thesis_scenario();
  return fuzz::only_input_errors([&] {
    const std::string source = "<stdin>";
    (void)cli::evaluate_model_request(scenario, parse_json_text(fuzz::as_text(data, size), source), source);
  });
}
