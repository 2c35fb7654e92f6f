// A gains file meets the scenario it runs on: `simulate -c`, `step -c` and
// `verify` say so when it was designed on another scenario (both named, with
// their hashes; --allow-other-scenario silences it) and refuse, before
// anything runs, when it was designed for another platform geometry.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lib/scenario/scenario_file.hpp"
#include "lib/scenario/gains_file.hpp"
#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

json scenario_doc(const std::string& name, double base_joint_radius = -1) {
  json s = {{"schema_version", 1},
            {"name", name},
            {"simulation", {{"sample_period", 0.001}, {"horizon", 0.05}}},
            {"cases", {{{"name", "c"}, {"trajectory", {{"type", "ch5_fast"}}}}}},
            {"uncertainty",
             {{"samples", 3}, {"parameters", {{"payload_mass", {{"distribution", "uniform"}, {"min", 0}, {"max", 50}}}}}}}};
  if (base_joint_radius > 0) {  // the thesis platform with its base joints on another circle
    json p = json::parse(read_file(std::filesystem::path(SPTUNE_SOURCE_DIR) / "scenarios/thesis/platform.json"))["platform"];
    p["base_joints"]["radius"] = base_joint_radius;
    s["platform"] = p;
  }
  return s;
}

// A gains file as `sptune design` writes it, for the scenario `designed_on`.
json gains_for(const json& designed_on, bool with_platform_hash = true) {
  const ScenarioSpec spec = load_scenario(designed_on, "<designed on>");
  json g = {{"schema_version", 1},
            {"controller",
             {{"type", "task_ismc"}, {"params", {{"g1", 120}, {"k", 6000}, {"kp", 40000.0}, {"kd", 400}, {"phi", 0.5}}}}},
            {"scenario", spec.name},
            {"scenario_hash", scenario_hash(spec)},
            {"seed", 1}};
  if (with_platform_hash) g["platform_hash"] = platform_hash(spec);
  return g;
}

class GainsScenario : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("gains-scenario"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string put(const std::string& name, const json& doc) {
    write_file(dir_ / name, doc.dump(2));
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(GainsScenario, TheScenarioItWasDesignedOnRunsWithoutAWord) {
  const json s = scenario_doc("alpha");
  const std::string scenario = put("alpha.json", s), gains = put("gains.json", gains_for(s));
  const auto r = run_sptune("simulate " + scenario + " -c " + gains + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err.find("designed on"), std::string::npos) << r.err;
}

// The hash covers a scenario's content, not the path it was read by: a fuzzy
// system keeps the path it came from (for messages) beside its inline text.
TEST_F(GainsScenario, AFuzzyDesignsScenarioReadByAnotherPathIsTheSameScenario) {
  const std::filesystem::path root(SPTUNE_SOURCE_DIR);
  const ScenarioSpec by_absolute_path = load_scenario_file(root / "scenarios/examples/robust_fsmc_pi.json");
  const ScenarioSpec via_other_folder =
      load_scenario_file(root / "scenarios/thesis/../examples/robust_fsmc_pi.json");
  EXPECT_EQ(scenario_hash(by_absolute_path), scenario_hash(via_other_folder));
  // ... and the committed design (run by a relative path) matches it.
  const json gains = json::parse(read_file(root / "results/fsmc-pi-design/gains.json"));
  EXPECT_EQ(gains["scenario_hash"].get<std::string>(), scenario_hash(by_absolute_path));
  // Where a system says it came from does not count; what it is does.
  json doc = json::parse(read_file(root / "scenarios/examples/robust_fsmc_pi.json"));
  const std::string fll = read_file(root / "scenarios/thesis/controllers/task_fsmc_switching.fll");
  auto hash_with = [&](const json& system) {
    doc["controller"]["params"]["switching"] = system;
    return scenario_hash(load_scenario(doc, "x.json"));
  };
  std::string edited = fll;
  edited.replace(edited.find("defuzzifier: Centroid 101"), 25, "defuzzifier: Centroid 201");
  EXPECT_EQ(hash_with({{"fll", fll}, {"source", "a.fll"}}), hash_with({{"fll", fll}, {"source", "/b/c.fll"}}));
  EXPECT_NE(hash_with({{"fll", fll}}), hash_with({{"fll", edited}}));
}

// A setting added to the format after designs were committed (arkode_erk's
// table) leaves the hash alone at its default, and changes it otherwise: the
// committed default design still matches the embedded scenario it names.
TEST_F(GainsScenario, ASettingAddedLaterChangesTheHashOnlyAwayFromItsDefault) {
  const std::filesystem::path root(SPTUNE_SOURCE_DIR);
  ScenarioSpec spec = embedded_scenario("design");
  const json gains = json::parse(read_file(root / "results/default-design/gains.json"));
  EXPECT_EQ(gains["scenario_hash"].get<std::string>(), scenario_hash(spec));
  const std::string before = scenario_hash(spec);
  spec.simulation.integrator.erk_table = "dormand_prince";
  EXPECT_EQ(scenario_hash(spec), before);
  spec.simulation.integrator.erk_table = "bogacki_shampine";
  EXPECT_NE(scenario_hash(spec), before);
}

TEST_F(GainsScenario, AnotherScenarioOnTheSamePlatformWarnsNamingBothUnlessAllowed) {
  const json designed = scenario_doc("alpha");
  json other = scenario_doc("beta");
  other["cases"][0]["disturbance_max"] = 20.0;
  const std::string scenario = put("beta.json", other), gains = put("gains.json", gains_for(designed));
  const std::string alpha_hash = scenario_hash(load_scenario(designed, "")),
                    beta_hash = scenario_hash(load_scenario(other, ""));
  ASSERT_NE(alpha_hash, beta_hash);
  for (const std::string command : {"simulate", "step"}) {
    const auto out = [&](const std::string& tag) {  // step prints its result and writes no folder
      return command == "step" ? std::string() : " --out " + (dir_ / tag).string();
    };
    const auto r = run_sptune(command + " " + scenario + " -c " + gains + out(command));
    EXPECT_EQ(r.exit_status, 0) << command << ": " << r.err;
    for (const std::string& word : {std::string("warning"), std::string("\"alpha\""), std::string("\"beta\""), alpha_hash,
                                    beta_hash, std::string("--allow-other-scenario")})
      EXPECT_NE(r.err.find(word), std::string::npos) << command << " does not say " << word << ":\n" << r.err;
    const auto quiet =
        run_sptune(command + " " + scenario + " -c " + gains + " --allow-other-scenario" + out(command + "-allowed"));
    EXPECT_EQ(quiet.exit_status, 0) << quiet.err;
    EXPECT_EQ(quiet.err.find("designed on"), std::string::npos) << quiet.err;
  }
  // verify takes the gains file as its input and the scenario with --scenario.
  const auto v = run_sptune("verify " + gains + " --scenario " + scenario + " --no-sensitivity --out " +
                            (dir_ / "verify").string());
  EXPECT_EQ(v.exit_status, 0) << v.err;
  EXPECT_NE(v.err.find(alpha_hash), std::string::npos) << v.err;
  EXPECT_NE(v.err.find(beta_hash), std::string::npos) << v.err;
}

TEST_F(GainsScenario, AnotherPlatformGeometryIsRefusedBeforeAnythingRuns) {
  const json designed = scenario_doc("alpha");
  const json other = scenario_doc("wide", 0.85);
  ASSERT_NE(platform_hash(load_scenario(designed, "")), platform_hash(load_scenario(other, "")));
  const std::string scenario = put("wide.json", other), gains = put("gains.json", gains_for(designed));
  const auto simulate_out = dir_ / "simulate", verify_out = dir_ / "verify";
  for (const std::string command :
       {"simulate " + scenario + " -c " + gains + " --allow-other-scenario --out " + simulate_out.string(),
        "step " + scenario + " -c " + gains,
        "verify " + gains + " --scenario " + scenario + " --no-sensitivity --out " + verify_out.string()}) {
    const auto r = run_sptune(command);
    EXPECT_EQ(r.exit_status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("another platform geometry"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(gains), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "") << command;
  }
  EXPECT_FALSE(std::filesystem::exists(simulate_out));
  EXPECT_FALSE(std::filesystem::exists(verify_out));
}

TEST_F(GainsScenario, AnOlderGainsFileWithoutPlatformHashIsOnlyWarnedAbout) {
  const json designed = scenario_doc("alpha");
  const json other = scenario_doc("wide", 0.85);
  const std::string scenario = put("wide.json", other), gains = put("gains.json", gains_for(designed, false));
  const auto r = run_sptune("simulate " + scenario + " -c " + gains + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sptune::test
