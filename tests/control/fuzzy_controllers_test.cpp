// The fuzzy controllers (thesis chapters 4 and 5): each reduces exactly to
// its crisp parent when its fuzzy part is switched off, adapts within its
// bounds when on, and tracks on a perfect model.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "lib/control/fuzzy_pid.hpp"
#include "lib/control/fuzzy_switching.hpp"
#include "lib/model/leg_kinematics.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

const std::filesystem::path kPresets = std::filesystem::path(SPTUNE_SCENARIO_DIR) / "thesis/controllers";

json preset_params(const std::string& name) { return read_json_file(kPresets / (name + ".json"))["params"]; }
JsonPath preset_path(const std::string& name) { return {(kPresets / (name + ".json")).string(), ""}; }

std::string traced(test::SimRig& rig, const std::string& type, const json& params, const JsonPath& at = {}) {
  TraceRecorder trace;
  const SimSummary s = rig.run(type, params, 3, &trace, at);
  EXPECT_EQ(s.status, SimStatus::completed) << type;
  return trace.csv();
}

test::SimRig short_rig(const char* trajectory, double horizon, double payload = 0.0) {
  test::SimRig rig(json{{"type", trajectory}}, payload);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = horizon;
  rig.setup.disturbance_max = 50.0;  // something for the laws to reject
  return rig;
}

TEST(FuzzyPid, WithAlphaZeroIsThePlainPidSampleForSample) {
  auto rig = short_rig("helix", 1.0, 100.0);
  json fuzzy = preset_params("fuzzy_pid");
  fuzzy["kp0"] = 1e6;
  fuzzy["kd0"] = 1e4;
  fuzzy["ki0"] = 1e3;
  fuzzy["alpha_scale"] = 0.0;
  const std::string a = traced(rig, "fuzzy_pid", fuzzy, preset_path("fuzzy_pid"));
  const std::string b = traced(rig, "pid", json{{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}});
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 1000u);
}

TEST(FuzzyPid, AdaptsItsGainsAndKeepsThemInsideTheirBounds) {
  const Platform nominal = Platform::from_spec(default_scenario().platform);
  auto spec = load_from_json<ControllerSpec>(read_json_file(kPresets / "fuzzy_pid.json"), preset_path("fuzzy_pid"));
  auto controller = make_controller(spec, nominal, preset_path("fuzzy_pid"));
  auto& pid = dynamic_cast<FuzzyPid&>(*controller);
  ControllerInput in;
  in.ts = 1e-4;
  in.legs_ref = leg_lengths(nominal, nominal.home_pose());
  in.legs = in.legs_ref;
  in.pose = in.rate = Vec6::Constant(std::nan(""));
  ControllerOutput out;
  ASSERT_EQ(controller->reset(in), ControlStatus::ok);
  // A growing positive error on leg 0 (E, ER positive small: alpha > 0 by
  // Table 2) and a fast-shrinking one on leg 1 (E positive, ER negative big:
  // alpha < 0): Kp of the first rises, that of the second falls, each to its
  // bound.
  const double kp0 = 8.5e7;
  for (int k = 0; k < 20000; ++k) {
    in.t = k * in.ts;
    in.legs(0) = in.legs_ref(0) - 1e-5;
    in.leg_rates(0) = -1e-4;
    in.legs(1) = in.legs_ref(1) - 1e-5;
    in.leg_rates(1) = 3e-4;
    ASSERT_EQ(controller->compute(in, out), ControlStatus::ok);
    for (int i = 0; i < 6; ++i) {
      ASSERT_GE(pid.kp()(i), 0.5 * kp0 - 1e-6);
      ASSERT_LE(pid.kp()(i), 1.5 * kp0 + 1e-6);
    }
  }
  EXPECT_NEAR(pid.kp()(0), 1.5 * kp0, 1e-6 * kp0);
  EXPECT_NEAR(pid.kp()(1), 0.5 * kp0, 1e-6 * kp0);
  EXPECT_GT(pid.kd()(1), 9e5);  // alpha < 0 times de/dt < 0
  // Leg 2 has no error: its tuner sees the others through C, but (4.3)
  // moves its gain with its own error only.
  EXPECT_DOUBLE_EQ(pid.kp()(2), kp0);
}

TEST(TaskFsmc, WithoutSwitchingIsTheTaskSmcWithoutSwitching) {
  auto rig = short_rig("ch5_fast", 1.0);
  json fsmc = preset_params("task_fsmc");
  fsmc["k"] = 0.0;
  const std::string a = traced(rig, "task_fsmc", fsmc, preset_path("task_fsmc"));
  const std::string b = traced(rig, "task_smc", json{{"lambda", 200}, {"k", 0.0}});
  EXPECT_EQ(a, b);
}

TEST(TaskFsmcPi, WithoutTheIntegralIsTheFsmc) {
  auto rig = short_rig("ch5_fast", 1.0, 200.0);
  json pi = preset_params("task_fsmc_pi");
  pi["ki"] = 0.0;
  json fsmc = preset_params("task_fsmc_5_2");
  const std::string a = traced(rig, "task_fsmc_pi", pi, preset_path("task_fsmc_pi"));
  const std::string b = traced(rig, "task_fsmc", fsmc, preset_path("task_fsmc_5_2"));
  EXPECT_EQ(a, b);
}

TEST(FuzzySwitching, HoldsALargeSlidingVariableAtTheEndsOfTheRangeExactly) {
  // The end values are kept from construction: they must be the inference at
  // the ends, bit for bit, inside the range the inference itself, NaN NaN.
  const auto path = kPresets / "task_fsmc_switching.fis";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  const auto system = std::make_shared<const CompiledFuzzy>(FuzzySystem::parse(text.str(), FuzzyFormat::fis, path.string()));
  Gains6 scale, gain;
  scale.value << 0.05, 0.05, 0.05, 0.1, 0.1, 0.1;
  gain.value << 100, 200, 300, 400, 500, 600;
  FuzzySwitching switching(system, scale, gain);
  auto ws = system->workspace();
  Vec6 s;
  s << -1.0, 7.5, 0.05, -0.1, 0.013, std::nan("");  // beyond, beyond, at the end, at the end, inside, NaN
  const Vec6 u = switching(s);
  const double at[5] = {-1.0, 1.0, 1.0, -1.0, 0.13};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(u(i), gain.value(i) * system->evaluate(at[i], ws)) << "axis " << i;
  EXPECT_NE(u(0), 0.0);
  EXPECT_TRUE(std::isnan(u(5)));
}

TEST(FuzzyControllers, ThesisPresetsTrackCh5FastWithLoadAndDisturbance) {
  for (const char* name : {"task_fsmc", "task_fsmc_5_2", "task_fsmc_pi"}) {
    SCOPED_TRACE(name);
    auto rig = short_rig("ch5_fast", 5.0, 200.0);
    const json spec = read_json_file(kPresets / (std::string(name) + ".json"));
    const SimSummary s = rig.run(spec["type"], spec["params"], 5, nullptr, preset_path(name));
    ASSERT_EQ(s.status, SimStatus::completed);
    double worst = 0.0;
    for (int i = 0; i < 3; ++i) worst = std::max(worst, s.metrics.max_abs_error[i]);
    EXPECT_LT(worst, 5e-3) << "position error (m) after settling";
  }
}

}  // namespace
}  // namespace sptune
