#include "lib/control/controller_registry.hpp"

#include <gtest/gtest.h>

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

TEST(ControllerRegistry, BuildsEveryTypeFromItsParameters) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  const std::vector<std::pair<std::string, nlohmann::json>> specs = {
      {"pid", {{"kp", 1e6}, {"kd", 1e4}, {"ki", 1e3}}},
      {"task_smc", {{"lambda", 200}, {"k", 1000}}},
      {"task_ismc", {{"g1", 117}, {"k", 7983}, {"kp", 4e4}, {"kd", 200}}},
      {"joint_ismc", {{"gs1", 500}, {"kp", 4e4}, {"kd", 400}, {"k", 6000}}},
      {"computed_torque_pd", {{"kp", 100}, {"kd", 20}}},
      {"hybrid_sync_smc", {{"lambda1", 1000}, {"lambda3", 500}, {"k", 1000}}}};
  EXPECT_EQ(controller_types().size(), specs.size());
  for (const auto& [type, params] : specs) {
    auto c = make_controller({type, params}, p, {});
    EXPECT_EQ(c->type(), type);
  }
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
