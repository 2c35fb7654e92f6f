// A controller file or a gains.json as `simulate -c` and `export` read it:
// the document, the controller spec (gains: its controller), the normalised
// parameters and the controller built on the thesis platform; then reset and
// a few samples of compute on a measurement drawn from the file's bytes
// (a pose near home, its rates, the leg lengths of a nearby pose), which
// must return a status, never crash.
#include "lib/scenario/gains_file.hpp"
#include "lib/config/json_file.hpp"
#include "lib/control/controller_registry.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/fuzz/input_stream.hpp"
#include "tests/fuzz/only_input_errors.hpp"
#include "tests/fuzz/thesis_platform.hpp"

using namespace sptune;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Platform& platform = fuzz::thesis_platform();
  return fuzz::only_input_errors([&] {
    const std::string source = "fuzz-controller.json";
    const nlohmann::json doc = parse_json_text(fuzz::as_text(data, size), source);
    JsonPath at;  // a gains file goes through load_gains, the export path
    const ControllerSpec spec = load_controller_document(doc, source, at);
    (void)normalized_parameters(spec, at);
    auto controller = make_controller(spec, platform, at);
    RandomStream stream = fuzz::input_stream(data, size);
    const auto draw = [&](double half_width) { return half_width * (2.0 * stream.uniform() - 1.0); };
    LegKinematics k;
    ControllerInput in;
    in.ts = 1e-3;
    in.seed = stream.next_u64();
    for (int sample = 0; sample < 4; ++sample) {
      in.t = sample * in.ts;
      in.ref.pose = platform.home_pose();
      for (int i = 0; i < 6; ++i) {
        in.ref.pose(i) += draw(i < 3 ? 0.05 : 0.1);
        in.ref.rate(i) = draw(1.0);
        in.ref.acc(i) = draw(50.0);
        in.pose(i) = in.ref.pose(i) + draw(i < 3 ? 0.01 : 0.02);
        in.rate(i) = in.ref.rate(i) + draw(0.5);
      }
      compute_leg_kinematics(platform, in.ref.pose, k);
      in.legs_ref = k.lengths;
      in.leg_rates_ref = k.jacobian * in.ref.rate;
      in.leg_acc_ref = k.jacobian * in.ref.acc + leg_bias_accelerations(k, in.ref.pose, in.ref.rate);
      compute_leg_kinematics(platform, in.pose, k);
      in.legs = k.lengths;
      in.leg_rates = k.jacobian * in.rate;
      ControllerOutput out;
      if (sample == 0 && controller->reset(in) != ControlStatus::ok) break;
      if (controller->compute(in, out) != ControlStatus::ok) break;
    }
  });
}
