// `sptune compare-lmi` end to end on a short run: every design is present
// with every metric, the LQR gain is the thesis', the LMI is verified, the
// thread count does not change the result, bad options fail cleanly.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

const char* kSmall = "--horizon 2 --population 8 --generations 2 --thesis-generations 2 --refine-evaluations 5";

json load(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

class CompareLmiCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("compare-lmi"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CompareLmiCli, WritesEveryDesignWithEveryMetric) {
  const auto r = run_sptune(std::string("-q compare-lmi ") + kSmall + " --threads 2 --out " + (dir_ / "a").string());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const json j = load(dir_ / "a" / "comparison.json");
  for (const char* name : {"lqr", "lmi", "thesis_ga", "thesis_ga_rerun", "sptune_ga"}) {
    ASSERT_TRUE(j["designs"].contains(name)) << name;
    const json& d = j["designs"][name];
    for (const char* key : {"K", "G", "rho_or_K1", "metrics"}) EXPECT_TRUE(d.contains(key)) << name << " " << key;
    for (const char* m : {"ise", "iae", "max_abs_x_after_1s", "c_s", "sum_abs_s_ts", "tv_u", "u_m", "decay_rate"})
      EXPECT_TRUE(d["metrics"].contains(m)) << name << " " << m;
    EXPECT_TRUE(std::filesystem::exists(dir_ / "a" / ("trace_" + std::string(name) + ".csv")));
  }
  const json K = j["lqr"]["K"];
  EXPECT_NEAR(K[0].get<double>(), 0.1176, 5e-5);
  EXPECT_NEAR(K[1].get<double>(), 1.2966, 5e-5);
  EXPECT_NEAR(K[2].get<double>(), 1.8956, 5e-5);
  EXPECT_TRUE(j["lmi"]["verified"].get<bool>());
  for (const auto& b : j["lmi"]["blocks"]) EXPECT_GE(b["min_eigenvalue"].get<double>(), -1e-7);
  EXPECT_TRUE(j["designs"]["lqr"]["G"].is_null());
  EXPECT_GT(j["designs"]["lqr"]["metrics"]["decay_rate"].get<double>(), 0.0);
  // The published thesis design is reproduced as given.
  EXPECT_DOUBLE_EQ(j["designs"]["thesis_ga"]["rho_or_K1"].get<double>(), 6.9109);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "a" / "comparison.md"));

  const auto r1 = run_sptune(std::string("-q compare-lmi ") + kSmall + " --threads 1 --out " + (dir_ / "b").string());
  ASSERT_EQ(r1.exit_status, 0) << r1.err;
  json a = j, b = load(dir_ / "b" / "comparison.json");
  for (json* x : {&a, &b}) {
    x->erase("seconds");
    for (auto& [k, v] : (*x)["ga_runs"].items()) v.erase("seconds");
  }
  EXPECT_EQ(a.dump(), b.dump());
}

TEST_F(CompareLmiCli, BadOptionsFailWithExitStatusTwo) {
  const auto r = run_sptune("compare-lmi --ts 0 --out " + (dir_ / "c").string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--ts"), std::string::npos) << r.err;
  const auto p = run_sptune("compare-lmi --population 7 --out " + (dir_ / "d").string());
  EXPECT_EQ(p.exit_status, 2);
  EXPECT_NE(p.err.find("population"), std::string::npos) << p.err;
  const auto w = run_sptune("compare-lmi --prefer 1,2 --out " + (dir_ / "e").string());
  EXPECT_EQ(w.exit_status, 2);
  EXPECT_NE(w.err.find("--prefer"), std::string::npos) << w.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "e"));
}

}  // namespace
}  // namespace sptune::test
