// `sptune fk-train` and `sptune fk --method nn|hybrid`, and a simulation
// whose pose comes from leg lengths through a trained network
// (`legs_hybrid`), end to end; and the bad inputs each refuses with exit 2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lib/model/leg_kinematics.hpp"
#include "lib/scenario/scenario_file.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FkCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = make_temp_dir("fk-cli");
    const auto r = run_sptune("-q fk-train --layers 12 --samples 800 --test-samples 100 --evaluations 600 --out " +
                              (dir_ / "net.json").string());
    ASSERT_EQ(r.exit_status, 0) << r.err;
    summary_ = nlohmann::json::parse(r.out);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string net() { return (dir_ / "net.json").string(); }
  static inline std::filesystem::path dir_;
  static inline nlohmann::json summary_;
};

std::string lengths_request(const Vec6& q) {
  return nlohmann::json{{"lengths", {q(0), q(1), q(2), q(3), q(4), q(5)}}}.dump(-1, ' ', false,
                                                                               nlohmann::json::error_handler_t::strict);
}

TEST_F(FkCli, TrainingWritesTheNetworkAndItsSummary) {
  EXPECT_EQ(summary_["layers"], nlohmann::json({6, 12, 6}));
  EXPECT_EQ(summary_["training"]["evaluations"].get<int>(), 600);
  EXPECT_GT(summary_["training"]["test_max_position_error"].get<double>(), 0.0);
  const auto file = nlohmann::json::parse(slurp(net()));
  EXPECT_EQ(file["schema_version"], 1);
  EXPECT_EQ(file["platform_hash"], summary_["platform_hash"]);
}

TEST_F(FkCli, LevenbergMarquardtTrainsThroughItsPluginAndAMissingPluginIsSaid) {
  const std::string args = "-q fk-train --trainer lm --layers 8 --samples 300 --test-samples 50 --evaluations 20 --out ";
  const auto r = run_sptune(args + (dir_ / "lm.json").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["training"]["trainer"], "lm");
  EXPECT_LE(summary["training"]["evaluations"].get<int>(), 20);
  EXPECT_LT(summary["training"]["train_mse"].get<double>(), 0.1);  // about 0.06 (L-BFGS: 0.12 after 40 gradients)
  // Without its plugin, the trainer says where it looked and what to do; no file is written.
  const auto missing = run_sptune_under("env SPTUNE_LM_PLUGIN=/nonexistent/sptune_ceres_lm.so",
                                        args + (dir_ / "none.json").string());
  EXPECT_EQ(missing.exit_status, 1) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent/sptune_ceres_lm.so: no such file"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("--trainer lbfgs"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "none.json"));
}

TEST_F(FkCli, HybridGivesTheExactPoseWithoutAStart) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  Vec6 pose;
  pose << 0.11, -0.07, 1.72, 0.12, -0.15, 0.09;
  const auto r = run_sptune("fk --method hybrid --net " + net(), lengths_request(leg_lengths(p, pose)));
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_TRUE(out["converged"].get<bool>());
  EXPECT_LE(out["iterations"].get<int>(), 4);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(out["pose"][i].get<double>(), pose(i), 1e-9) << i;
    EXPECT_NEAR(out["network_pose"][i].get<double>(), pose(i), 0.02) << i;
  }
  const auto nn = run_sptune("fk --method nn --net " + net(), lengths_request(leg_lengths(p, pose)));
  ASSERT_EQ(nn.exit_status, 0) << nn.err;
  EXPECT_EQ(nlohmann::json::parse(nn.out)["iterations"], 0);
}

TEST_F(FkCli, BadNetworksAndLengthsAreRefusedWithExit2) {
  const Platform p = Platform::from_spec(default_scenario().platform);
  const std::string home = lengths_request(leg_lengths(p, p.home_pose()));
  auto refused = [&](const std::string& args, const std::string& input, const std::string& expected) {
    const auto r = run_sptune(args, input);
    EXPECT_EQ(r.exit_status, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  };
  refused("fk --method hybrid", home, "--net");
  refused("fk --method nr --net " + net(), home, "--net");
  // Truncated file.
  const std::string text = slurp(net());
  write_file(dir_ / "truncated.json", text.substr(0, text.size() / 3));
  refused("fk --method nn --net " + (dir_ / "truncated.json").string(), home, "truncated.json");
  // Trained for another platform: the scenario's geometry differs.
  auto scenario = nlohmann::json::parse(std::string(default_scenario_text()));
  scenario["platform"]["base_joints"]["radius"] = 0.85;
  write_file(dir_ / "other.json", scenario.dump());
  refused("fk --method hybrid --net " + net() + " --scenario " + (dir_ / "other.json").string(), home,
          "another platform");
  // A leg far outside the training range.
  Vec6 q = leg_lengths(p, p.home_pose());
  q(2) += 0.5;
  refused("fk --method hybrid --net " + net(), lengths_request(q), "training range");
  refused("fk-train --layers 0 --out " + (dir_ / "x.json").string(), "", "--layers");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.json"));
}

nlohmann::json loop_scenario(const std::string& mode, const std::string& network) {
  const auto loaded = nlohmann::json::parse(slurp(std::filesystem::path(SPTUNE_SOURCE_DIR) /
                                                 "scenarios/thesis/ch5_fast_loaded.json"));
  nlohmann::json s = {{"schema_version", 1}, {"name", "fk-loop"}, {"controller", loaded["controller"]}};
  s["simulation"] = {{"sample_period", 1e-3}, {"horizon", 0.5}, {"measurement", {{"mode", mode}}}};
  if (!network.empty()) s["simulation"]["measurement"]["network"] = network;
  s["cases"] = {{{"name", "fast"}, {"trajectory", {{"type", "ch5_fast"}}}}};
  return s;
}

TEST_F(FkCli, SimulationOnLegsHybridMatchesLegsAndCountsNoFallback) {
  auto metrics = [&](const std::string& mode, const std::string& name) {
    write_file(dir_ / (name + ".json"), loop_scenario(mode, mode == "legs_hybrid" ? "net.json" : "").dump());
    const auto r = run_sptune("-q simulate " + (dir_ / (name + ".json")).string() + " --out " + (dir_ / name).string());
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return nlohmann::json::parse(slurp(dir_ / name / "metrics.json"))["cases"][0]["metrics"];
  };
  const auto hybrid = metrics("legs_hybrid", "hybrid"), legs = metrics("legs", "legs");
  ASSERT_TRUE(hybrid.contains("sensing")) << hybrid.dump();
  EXPECT_EQ(hybrid["sensing"]["method"], "hybrid");
  EXPECT_EQ(hybrid["sensing"]["fallbacks"], 0);
  EXPECT_LT(hybrid["sensing"]["max_position_error"].get<double>(), 1e-9);
  EXPECT_EQ(legs["sensing"]["method"], "nr");
  for (const char* d : {"x", "y", "z", "alpha", "beta", "gamma"})
    EXPECT_NEAR(hybrid["max_abs_error"][d].get<double>(), legs["max_abs_error"][d].get<double>(), 1e-9) << d;
}

TEST_F(FkCli, ScenarioWithABadNetworkIsRefusedBeforeSimulating) {
  auto refused = [&](const nlohmann::json& s, const std::string& expected) {
    write_file(dir_ / "bad.json", s.dump());
    const auto r = run_sptune("-q simulate " + (dir_ / "bad.json").string() + " --out " + (dir_ / "bad").string());
    EXPECT_EQ(r.exit_status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad"));
  };
  refused(loop_scenario("legs_hybrid", ""), "/simulation/measurement");      // no network named
  refused(loop_scenario("legs", "net.json"), "/simulation/measurement/network");  // a network nobody uses
  refused(loop_scenario("legs_nn", "missing.json"), "missing.json");
  auto other = loop_scenario("legs_hybrid", "net.json");
  other["platform"] = nlohmann::json::parse(std::string(default_scenario_text()))["platform"];
  other["platform"]["platform_joints"]["radius"] = 0.45;
  refused(other, "another platform");
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(StrokeCli, ModelSaysWhenAPoseNeedsLegsOutsideTheStrokeAndFkRefusesSuchLengths) {
  const auto dir = make_temp_dir("stroke-cli");
  nlohmann::json s = nlohmann::json::parse(read_file(std::string(SPTUNE_SOURCE_DIR) + "/scenarios/thesis/platform.json"));
  s["platform"]["legs"]["stroke"] = {{"min_length", 1.5}, {"max_length", 1.7}};
  write_file(dir / "p.json", s.dump());
  const std::string scenario = " -s " + (dir / "p.json").string();
  const auto high = run_sptune("model" + scenario, R"({"pose": [0, 0, 1.713, 0, 0, 0]})");  // legs 1.7469 m
  ASSERT_EQ(high.exit_status, 0) << high.err;
  const auto answer = nlohmann::json::parse(high.out);
  EXPECT_FALSE(answer["in_stroke"].get<bool>());
  EXPECT_EQ(answer["stroke_violation"], "leg 1 length 1.74689 m above max_length 1.7 m");
  const auto home = run_sptune("model" + scenario, R"({"pose": [0, 0, 1.563, 0, 0, 0]})");
  EXPECT_TRUE(nlohmann::json::parse(home.out)["in_stroke"].get<bool>());
  const auto fk = run_sptune("fk" + scenario, R"({"lengths": [1.6, 1.6, 1.45, 1.6, 1.6, 1.6]})");
  EXPECT_EQ(fk.exit_status, 2);
  EXPECT_NE(fk.err.find("/lengths/2: outside the platform's stroke: leg 3 length 1.45 m below min_length 1.5 m"),
            std::string::npos)
      << fk.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
