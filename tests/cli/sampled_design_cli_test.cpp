// Designs over sampled uncertainty end to end through the CLI: the front does
// not depend on the thread or rank count, run.json holds the design samples,
// the out-of-sample proof and the genes at a bound, and bad input fails
// before anything runs, naming the key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/cli/run_command.hpp"
#include "tests/cli/small_design.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

// The small design over 3 draws of payload, disturbance and computation
// delay, proved on 20 fresh draws.
json sampled_design() {
  json s = small_design(0.3, 2);
  s["uncertainty"] = json::parse(R"({
    "parameters": {
      "payload_mass": {"distribution": "uniform", "min": 0, "max": 250},
      "disturbance_max": {"distribution": "uniform", "min": 0, "max": 100},
      "computation_delay": {"distribution": "choice", "values": [0, 1]}},
    "limits": [{"metric": "max_error", "max": 0.005}],
    "target_failure_probability": 0.01})");
  s["cases"].erase(1);  // the payload is drawn
  s["design"]["uncertainty"] = {{"samples", 3}, {"verify_samples", 20}};
  s["design"]["objectives"][0]["aggregate"] = "cvar";
  s["design"]["objectives"][0]["alpha"] = 0.5;
  s["design"]["constraints"] = json::array({{{"type", "max_failure_rate"}, {"limit", 0.34}}});
  return s;
}

class SampledDesignCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("sampled-design"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string scenario(const json& s, const std::string& name = "sampled.json") {
    write_file(dir_ / name, s.dump(2));
    return (dir_ / name).string();
  }
  std::string out(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(SampledDesignCli, ThreadsAndRanksDoNotChangeTheFrontAndTheProofIsRecorded) {
  const std::string file = scenario(sampled_design());
  const CommandResult one = run_sptune("design " + file + " --no-refine --threads 1 --out " + out("t1"));
  ASSERT_EQ(one.exit_status, 0) << one.err;
  const CommandResult two = run_sptune("design " + file + " --no-refine --threads 2 -q --out " + out("t2"));
  ASSERT_EQ(two.exit_status, 0) << two.err;
  EXPECT_EQ(read_file(dir_ / "t1/pareto.csv"), read_file(dir_ / "t2/pareto.csv"));
  EXPECT_EQ(read_file(dir_ / "t1/gains.json"), read_file(dir_ / "t2/gains.json"));

  const json run = json::parse(read_file(dir_ / "t1/run.json"));
  ASSERT_EQ(run["design_samples"]["values"].size(), 3u);
  EXPECT_EQ(run["design_samples"]["parameters"],
            json::array({"payload_mass", "disturbance_max", "computation_delay"}));
  ASSERT_GE(run["out_of_sample"].size(), 1u);
  const json& proof = run["out_of_sample"][0];
  EXPECT_EQ(proof["design"], "final");
  EXPECT_EQ(proof["samples"], 20);
  EXPECT_EQ(proof["design_samples"], 3);
  const auto interval = proof["failure_interval_95"].get<std::vector<double>>();
  const double p = proof["failure_probability"].get<double>();
  EXPECT_LE(interval[0], p);
  EXPECT_GE(interval[1], p);
  EXPECT_GT(interval[1], 0.01);  // 20 samples cannot show 1 %: the target warning must say so
  EXPECT_NE(one.err.find("exceeds the scenario's target_failure_probability"), std::string::npos) << one.err;
  EXPECT_NE(one.out.find("out of sample (final design, 20 fresh samples)"), std::string::npos) << one.out;
  ASSERT_EQ(proof["objectives"].size(), 2u);
  EXPECT_EQ(proof["objectives"][0]["metric"], "worst rms_error[x,y,z]");
  EXPECT_TRUE(run.contains("bound_contacts"));
  // The first objective's label says its aggregate.
  EXPECT_NE(read_file(dir_ / "t1/pareto.csv").find("cvar(0.5) rms_error[x,y,z]"), std::string::npos);

  for (int ranks : {2, 3}) {
    const std::string o = out("ranks" + std::to_string(ranks));
    const CommandResult r = run_sptune_under(mpirun(ranks), "design " + file + " --no-refine --threads 1 -q --mpi --out " + o);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    for (const char* f : {"pareto.csv", "pareto.json", "gains.json"})
      EXPECT_EQ(read_file(dir_ / "t1" / f), read_file(std::filesystem::path(o) / f)) << f << ", " << ranks << " ranks";
  }
}

TEST_F(SampledDesignCli, BadInputFailsBeforeAnythingRunsNamingTheKey) {
  auto expect_error = [&](const json& s, const std::string& needle) {
    const CommandResult r = run_sptune("design " + scenario(s, "bad.json") + " -q --out " + out("bad"));
    EXPECT_EQ(r.exit_status, 2) << needle << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad")) << needle;
  };
  json s = sampled_design();
  s["design"]["uncertainty"]["samples"] = 0;
  expect_error(s, "/design/uncertainty/samples");
  s = sampled_design();
  s["design"]["objectives"][1]["aggregate"] = "quantile";
  s["design"]["objectives"][1]["p"] = 1.0;
  expect_error(s, "/design/objectives/1/p");
  s["design"]["objectives"][1]["p"] = 0.0;
  expect_error(s, "/design/objectives/1/p");
  s["design"]["objectives"][1].erase("p");
  expect_error(s, "a quantile needs \"p\"");
  s = sampled_design();
  s["design"]["objectives"][0]["alpha"] = 0.0;
  expect_error(s, "/design/objectives/0/alpha");
  s["design"]["objectives"][0]["alpha"] = 1.5;
  expect_error(s, "/design/objectives/0/alpha");
  s = sampled_design();
  s.erase("uncertainty");
  expect_error(s, "/design/uncertainty: the design samples the scenario's \"uncertainty\" section");
  s = sampled_design();
  s["design"]["constraints"] = json::array({{{"type", "max_overshoot"}, {"limit", 5}}});
  expect_error(s, "max_overshoot acts on case \"no_load\", which has no step analysis");
  s = sampled_design();
  s["design"].erase("uncertainty");
  expect_error(s, "max_failure_rate counts failed design samples");
  s = sampled_design();
  s["design"]["constraints"][0]["limit"] = 1.0;
  expect_error(s, "a failure rate limit lies in [0, 1)");
  s = sampled_design();
  s["design"]["uncertainty"]["extra_samples"] = json::parse(R"([{"payload_mas": 0}])");
  expect_error(s, "/design/uncertainty/extra_samples/0/payload_mas: unknown parameter");
  expect_error(s, "did you mean \"payload_mass\"");
  s["design"]["uncertainty"]["extra_samples"] = json::parse(R"([{"payload_mass": 300}])");
  expect_error(s, "/design/uncertainty/extra_samples/0/payload_mass: pinned at 300, which its distribution cannot draw ([0, 250])");
  s["design"]["uncertainty"]["extra_samples"] = json::parse(R"([{}, {"computation_delay": 2}])");
  expect_error(s, "/design/uncertainty/extra_samples/1/computation_delay: pinned at 2");
  s = sampled_design();
  s["design"]["prefer"] = json::array({0, 0});
  expect_error(s, "/design/prefer");
}

}  // namespace
}  // namespace sptune::test
