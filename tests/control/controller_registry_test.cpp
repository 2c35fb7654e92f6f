#include "lib/control/controller_registry.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lib/config/input_error.hpp"
#include "lib/model/platform.hpp"
#include "lib/scenario/scenario_file.hpp"

namespace sptune {
namespace {

std::string error_of(const ControllerSpec& spec) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  try {
    make_controller(spec, p, JsonPath{"c.json", "/controller"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kPresets = std::string(SPTUNE_SCENARIO_DIR) + "/thesis/controllers/";

TEST(ControllerRegistry, BuildsEveryTypeFromItsParameters) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  const std::vector<std::pair<std::string, nlohmann::json>> specs = {
      {"pid", {{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}}},
      {"task_smc", {{"lambda", 200}, {"k", 1000}}},
      {"task_ismc", {{"g1", 117}, {"k", 7983}, {"kp", 4e4}, {"kd", 200}}},
      {"joint_ismc", {{"gs1", 500}, {"kp", 4e4}, {"kd", 400}, {"k", 6000}}},
      {"computed_torque_pd", {{"kp", 100}, {"kd", 20}}},
      {"hybrid_sync_smc", {{"lambda1", 1000}, {"lambda3", 500}, {"k", 1000}}},
      {"fuzzy_pid", {{"kp0", 1e6}, {"kd0", 1e4}, {"tuner", {{"file", kPresets + "fuzzy_pid_tuner.fis"}}}}},
      {"task_fsmc", {{"lambda", 6}, {"k", 6000}, {"s_scale", 0.05}, {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}}},
      {"task_fsmc_pi",
       {{"lambda", 6}, {"k", 6000}, {"ki", 5000}, {"s_scale", 0.05}, {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}}},
      {"task_nfsmc",
       {{"lambda", 200}, {"k", 3e4}, {"s_scale", 0.01}, {"network_scale", 3000},
        {"switching", {{"file", kPresets + "task_fsmc_switching.fis"}}}}}};
  EXPECT_EQ(controller_types().size(), specs.size());
  for (const auto& [type, params] : specs) {
    auto c = make_controller({type, params}, p, {});
    EXPECT_EQ(c->type(), type);
  }
}

TEST(ControllerRegistry, AFuzzySystemThatDoesNotFitTheControllerNamesFileAndKey) {
  // The two-input tuner as a switching system, and the reverse.
  const std::string msg = error_of(
      {"task_fsmc", {{"lambda", 6}, {"k", 6000}, {"s_scale", 0.05}, {"switching", {{"file", kPresets + "fuzzy_pid_tuner.fis"}}}}});
  EXPECT_NE(msg.find("/controller/params/switching"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fuzzy_pid_tuner.fis"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must have 1 input"), std::string::npos) << msg;
  const std::string msg2 =
      error_of({"fuzzy_pid", {{"kp0", 1}, {"kd0", 1}, {"tuner", {{"file", kPresets + "task_fsmc_switching.fis"}}}}});
  EXPECT_NE(msg2.find("must have 2 inputs"), std::string::npos) << msg2;
  const std::string msg3 = error_of({"fuzzy_pid", {{"kp0", 1}, {"kd0", 1}, {"tuner", {{"file", "nope.fis"}}}}});
  EXPECT_NE(msg3.find("cannot open fuzzy system file"), std::string::npos) << msg3;
}

TEST(ControllerRegistry, AFuzzySystemWithoutADefaultIsRefused) {
  // Where no rule fires, an FLL output without a default gives NaN: a
  // controller must not be built on it.
  std::ifstream in(kPresets + "task_fsmc_switching.fll");
  std::stringstream text;
  text << in.rdbuf();
  std::string fll = text.str();
  const std::string from = "default: 0";
  fll.replace(fll.find(from), from.size(), "default: nan");
  const std::string msg =
      error_of({"task_fsmc", {{"lambda", 6}, {"k", 6000}, {"s_scale", 0.05}, {"switching", {{"fll", fll}}}}});
  EXPECT_NE(msg.find("has no default"), std::string::npos) << msg;
}

TEST(ControllerRegistry, NormalizedParametersFillDefaultsAndExpandShared) {
  const nlohmann::json n = normalized_parameters({"task_ismc", {{"g1", 117}, {"k", 1}, {"kp", 2}, {"kd", 3}}}, {});
  EXPECT_EQ(n["phi"], 0.01);
  ASSERT_EQ(n["g1"].size(), 6u);
  EXPECT_EQ(n["g1"][5], 117.0);
}

TEST(ControllerRegistry, BadSpecsNameTheKey) {
  EXPECT_NE(error_of({"task_ismx", {}}).find("c.json: /controller/type: unknown controller type \"task_ismx\" (did you mean \"task_ismc\"?)"),
            std::string::npos);
  EXPECT_NE(error_of({"pid", {{"kp", 1}, {"kd", 1}, {"kq", 1}}}).find("/controller/params: unknown key \"kq\""),
            std::string::npos);
  EXPECT_NE(error_of({"pid", {{"kp", -1}, {"kd", 1}}}).find("/controller/params/kp: value -1 out of range"),
            std::string::npos);
  EXPECT_NE(error_of({"pid", {{"kp", {1, 2, 3}}, {"kd", 1}}}).find("a number or an array of 6 numbers"),
            std::string::npos);
  EXPECT_NE(error_of({"pid", {{"kd", 1}}}).find("missing required key \"kp\""), std::string::npos);
}

}  // namespace
}  // namespace sptune
