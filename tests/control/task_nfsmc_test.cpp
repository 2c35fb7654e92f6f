// The platform neuro-fuzzy SMC: with its networks frozen it is the fuzzy SMC
// sample for sample; its networks start from the simulation's seed, so the
// same seed gives the same run; it learns (the loaded loop changes); bad
// parameters name their key.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/config/input_error.hpp"
#include "tests/control/sim_rig.hpp"

namespace sptune {
namespace {

using nlohmann::json;

const std::string kFis = std::string(SPTUNE_SCENARIO_DIR) + "/thesis/controllers/task_fsmc_switching.fis";

json fsmc_params() {
  return {{"lambda", 200}, {"k", {3e4, 3e4, 3e4, 3e3, 3e3, 3e3}}, {"s_scale", 0.01}, {"switching", {{"file", kFis}}}};
}
json nfsmc_params(double learning_rate) {
  json p = fsmc_params();
  p["network_scale"] = {3000, 3000, 3000, 30, 30, 30};
  p["network"] = {{"learning_rate", learning_rate}};
  return p;
}

test::SimRig loaded_rig() {
  test::SimRig rig(json{{"type", "ch5_fast"}}, 200.0);
  rig.setup.options.sample_period = 1e-3;
  rig.setup.options.horizon = 1.0;
  rig.setup.disturbance_max = 50.0;
  rig.setup.friction = FrictionSpec{};  // the thesis' actuator friction, which the nominal model lacks
  return rig;
}

std::string traced(test::SimRig& rig, const std::string& type, const json& params, std::uint64_t seed) {
  TraceRecorder trace;
  const SimSummary s = rig.run(type, params, seed, &trace);
  EXPECT_EQ(s.status, SimStatus::completed) << s.reason;
  return trace.csv();
}

TEST(TaskNfsmc, WithFrozenNetworksIsTheFuzzySmcSampleForSample) {
  auto rig = loaded_rig();
  const std::string a = traced(rig, "task_nfsmc", nfsmc_params(0.0), 3);
  const std::string b = traced(rig, "task_fsmc", fsmc_params(), 3);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_NE(traced(rig, "task_nfsmc", nfsmc_params(0.1), 3), b);  // training changes the loop
}

TEST(TaskNfsmc, SameSeedSameRunAndTheSeedPicksTheInitialWeights) {
  auto rig = loaded_rig();
  const std::string a = traced(rig, "task_nfsmc", nfsmc_params(0.1), 3);
  EXPECT_EQ(traced(rig, "task_nfsmc", nfsmc_params(0.1), 3), a);
  rig.setup.disturbance_max = 0.0;  // so that only the controller's stream depends on the seed
  EXPECT_NE(traced(rig, "task_nfsmc", nfsmc_params(0.1), 4), traced(rig, "task_nfsmc", nfsmc_params(0.1), 3));
}

std::string error_of(const json& params) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  try {
    make_controller({"task_nfsmc", params}, p, JsonPath{"c.json", "/controller"});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TaskNfsmc, BadParametersNameTheirKey) {
  json p = nfsmc_params(0.1);
  p["network"]["hidden"] = 0;
  EXPECT_NE(error_of(p).find("/controller/params/network/hidden"), std::string::npos) << error_of(p);
  p = nfsmc_params(0.1);
  p["network"]["learning_rate"] = std::nan("");
  EXPECT_NE(error_of(p).find("/controller/params/network/learning_rate"), std::string::npos) << error_of(p);
  p = nfsmc_params(0.1);
  p["network"]["learning_rate"] = -1.0;
  EXPECT_NE(error_of(p).find("/controller/params/network/learning_rate"), std::string::npos) << error_of(p);
  p = nfsmc_params(0.1);
  p["lambda"] = 0.0;
  EXPECT_NE(error_of(p).find("/controller/params/lambda"), std::string::npos) << error_of(p);
}

}  // namespace
}  // namespace sptune
