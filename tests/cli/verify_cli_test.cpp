// `sptune verify` end to end: a point uncertainty gives exactly `sptune
// simulate`'s metrics, the same seed the same bytes for any thread count, the
// worst sample reruns from its scenario, and bad input fails (exit 2) before
// anything runs.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/cli/run_command.hpp"

namespace sptune::test {
namespace {

using nlohmann::json;

// A short loaded ch5_fast case at Ts = 1 ms with the thesis ISMC.
json short_scenario(const json& parameters, const json& extra = json::object()) {
  json s = {{"schema_version", 1},
            {"name", "verify-test"},
            {"controller",
             {{"type", "task_ismc"},
              {"params", {{"g1", 120}, {"k", 6000}, {"kp", 40000.0}, {"kd", 400}, {"phi", 0.5}}}}},
            {"simulation", {{"sample_period", 0.001}, {"horizon", 0.4}}},
            {"cases",
             {{{"name", "loaded"},
               {"trajectory", {{"type", "ch5_fast"}}},
               {"payload", {{"mass", 200.0}, {"inertia", {{12.5, 0, 0}, {0, 12.5, 0}, {0, 0, 25.0}}}}},
               {"disturbance_max", 50.0}}}},
            {"uncertainty", {{"parameters", parameters}}}};
  s["uncertainty"].update(extra);
  return s;
}

// An RFC 4180 reader (quoted fields with doubled quotes; no newlines inside).
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(p));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        row.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        row.emplace_back();
      } else {
        row.back() += c;
      }
    }
    rows.push_back(row);
  }
  return rows;
}

class VerifyCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir("verify-cli"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(VerifyCli, PointUncertaintyGivesExactlyTheMetricsOfSimulate) {
  // Every distribution a point at the case's own value.
  const json points = {{"payload_mass", {{"distribution", "choice"}, {"values", {200.0}}}},
                       {"viscous_friction", {{"distribution", "uniform"}, {"min", 50.0}, {"max", 50.0}}},
                       {"disturbance_max", {{"distribution", "normal"}, {"mean", 50.0}, {"std", 0.0}}},
                       {"leg_mass_scale", {{"distribution", "uniform"}, {"min", 1.0}, {"max", 1.0}}}};
  write_file(dir_ / "s.json", short_scenario(points).dump(2));
  const auto v = run_sptune("-q verify " + (dir_ / "s.json").string() + " -n 3 --no-sensitivity --out " + (dir_ / "v").string());
  ASSERT_EQ(v.exit_status, 0) << v.err;
  const auto rows = read_csv(dir_ / "v" / "samples.csv");
  ASSERT_EQ(rows.size(), 4u);
  const auto& header = rows[0];
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t peak = column("worst peak_force"), rms = column("worst rms_error[x,y,z]"),
                    orientation = column("worst max_error[alpha,beta,gamma]");
  for (const auto& row : rows) EXPECT_EQ(row.size(), header.size());
  for (std::size_t j = 1; j < rows.size(); ++j) {
    const std::string seed = rows[j][1];
    const auto s = run_sptune("-q simulate " + (dir_ / "s.json").string() + " --seed " + seed + " --out " +
                              (dir_ / ("sim" + seed)).string());
    ASSERT_EQ(s.exit_status, 0) << s.err;
    const auto m = json::parse(read_file(dir_ / ("sim" + seed) / "metrics.json"))["cases"][0]["metrics"];
    EXPECT_EQ(std::stod(rows[j][peak]), m["effort"]["peak_force"].get<double>()) << "sample " << j;
    double worst_rms = 0.0, worst_orientation = 0.0;
    for (const char* dof : {"x", "y", "z"}) worst_rms = std::max(worst_rms, m["rms_error"][dof].get<double>());
    for (const char* dof : {"alpha", "beta", "gamma"})
      worst_orientation = std::max(worst_orientation, m["max_abs_error"][dof].get<double>());
    EXPECT_EQ(std::stod(rows[j][rms]), worst_rms) << "sample " << j;
    EXPECT_EQ(std::stod(rows[j][orientation]), worst_orientation) << "sample " << j;
  }
  const auto report = json::parse(read_file(dir_ / "v" / "verify.json"));
  const auto seed = report["worst_sample"]["seed"].get<std::uint64_t>();
  const auto s = run_sptune("-q simulate " + (dir_ / "s.json").string() + " --seed " + std::to_string(seed) + " --out " +
                            (dir_ / "simw").string());
  ASSERT_EQ(s.exit_status, 0) << s.err;
  const auto m = json::parse(read_file(dir_ / "simw" / "metrics.json"))["cases"][0]["metrics"];
  double worst_rms = 0.0;
  for (const char* dof : {"x", "y", "z"}) worst_rms = std::max(worst_rms, m["rms_error"][dof].get<double>());
  EXPECT_EQ(report["worst_sample"]["metrics"]["worst rms_error[x,y,z]"].get<double>(), worst_rms);
  EXPECT_EQ(report["failure_probability"]["failures"], 0);
}

TEST_F(VerifyCli, SameSeedSameBytesForAnyThreadCountAndTheWorstSampleReruns) {
  const json spread = {{"payload_mass", {{"distribution", "uniform"}, {"min", 0.0}, {"max", 250.0}}},
                       {"payload_com_x", {{"distribution", "normal"}, {"mean", 0.0}, {"std", 0.02}}},
                       {"coulomb_friction", {{"distribution", "uniform"}, {"min", 10.0}, {"max", 40.0}}},
                       {"computation_delay", {{"distribution", "choice"}, {"values", {0, 1}}}}};
  write_file(dir_ / "s.json", short_scenario(spread, {{"sensitivity_step", 0.1}}).dump(2));
  std::string bytes[2], csv[2];
  for (int t : {1, 2}) {
    const auto out = dir_ / ("t" + std::to_string(t));
    const auto v = run_sptune("-q verify " + (dir_ / "s.json").string() + " -n 12 --seed 5 --threads " +
                              std::to_string(t) + " --out " + out.string());
    ASSERT_EQ(v.exit_status, 0) << v.err;
    bytes[t - 1] = read_file(out / "verify.json");
    csv[t - 1] = read_file(out / "samples.csv");
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(csv[0], csv[1]);
  const auto report = json::parse(bytes[0]);
  EXPECT_EQ(report["schema_version"], 1);
  EXPECT_EQ(report["samples"], 12);
  EXPECT_EQ(report["sensitivity"]["ranked"].size(), 5u);  // g1, k, kp, kd, phi
  const auto fp = report["failure_probability"];
  EXPECT_EQ(fp["interval"].size(), 2u);
  // The worst sample's scenario reruns it exactly under `sptune simulate`.
  const auto seed = report["worst_sample"]["seed"].get<std::uint64_t>();
  const auto s = run_sptune("-q simulate " + (dir_ / "t1" / "worst-sample.json").string() + " --seed " +
                            std::to_string(seed) + " --out " + (dir_ / "w").string());
  ASSERT_LE(s.exit_status, 1) << s.err;
  const auto m = json::parse(read_file(dir_ / "w" / "metrics.json"))["cases"][0]["metrics"];
  EXPECT_EQ(report["worst_sample"]["metrics"]["worst peak_force"].get<double>(), m["effort"]["peak_force"].get<double>());
  EXPECT_TRUE(json::parse(read_file(dir_ / "t1" / "run.json"))["worst_sample_rerun_identical"].get<bool>());
}

TEST_F(VerifyCli, SensitivityVariesTheDesignSectionsSearchedGains) {
  json s = short_scenario({{"payload_mass", {{"distribution", "uniform"}, {"min", 150.0}, {"max", 250.0}}}});
  s["design"] = {{"controller", "task_ismc"}, {"search", {{"k", {{"lower", 100}, {"upper", 20000}}},
                                                          {"kp", {{"lower", 1000}, {"upper", 200000}}}}},
                 {"params", s["controller"]["params"]},
                 {"objectives", {{{"metric", "rms_error"}}}}};  // a whole design section: the scenario is checked
  write_file(dir_ / "s.json", s.dump(2));
  const auto v = run_sptune("-q verify " + (dir_ / "s.json").string() + " -n 2 --out " + (dir_ / "v").string());
  ASSERT_EQ(v.exit_status, 0) << v.err;
  std::set<std::string> gains;
  const json report = json::parse(read_file(dir_ / "v" / "verify.json"));
  for (const auto& g : report["sensitivity"]["ranked"]) gains.insert(g["gain"].get<std::string>());
  EXPECT_EQ(gains, (std::set<std::string>{"k", "kp"}));
}

TEST_F(VerifyCli, AutoIsChosenOnceForEverySampleAndCertifyChecksTheNominalCases) {
  json s = short_scenario({{"payload_mass", {{"distribution", "uniform"}, {"min", 0.0}, {"max", 200.0}}}});
  s["simulation"]["integrator"] = {{"method", "auto"}};
  write_file(dir_ / "s.json", s.dump(2));
  const auto v = run_sptune("verify " + (dir_ / "s.json").string() + " -n 3 --no-sensitivity --certify --out " +
                            (dir_ / "v").string());
  ASSERT_EQ(v.exit_status, 0) << v.err;
  EXPECT_NE(v.err.find("integrator auto:"), std::string::npos) << v.err;
  const json run = json::parse(std::ifstream(dir_ / "v" / "run.json"));
  const json& chosen = run.at("integrator_choice").at("chosen");
  EXPECT_TRUE(chosen["method"] == "rk4" || chosen["method"] == "cvode_adams") << chosen.dump();
  const json& cert = run.at("fixed_step_certificate");
  if (chosen["method"] == "rk4") {
    // The nominal cases at the chosen step pass, as the choice said they would.
    EXPECT_TRUE(cert.at("passed").get<bool>()) << cert.dump();
    EXPECT_EQ(cert.at("checked").at("rk4_max_step"), chosen.at("rk4_max_step"));
  } else {
    EXPECT_TRUE(cert.contains("skipped"));
  }
}

TEST_F(VerifyCli, BadInputFailsBeforeAnythingRuns) {
  const auto check = [&](const json& parameters, const std::string& args, const std::string& needle) {
    write_file(dir_ / "bad.json", short_scenario(parameters).dump(2));
    const auto out = dir_ / "never";
    const auto r = run_sptune("verify " + (dir_ / "bad.json").string() + " " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "an output folder was made for bad input";
  };
  const json ok = {{"payload_mass", {{"distribution", "uniform"}, {"min", 100.0}, {"max", 200.0}}}};
  check({{"payload_mass", {{"distribution", "uniform"}, {"min", 300.0}, {"max", 200.0}}}}, "", "exceeds max");
  check({{"payload_mass", {{"distribution", "normal"}, {"mean", 200.0}, {"std", -3.0}}}}, "", "/uncertainty/parameters/payload_mass/std");
  check({{"payload_mas", {{"distribution", "uniform"}, {"min", 1.0}, {"max", 2.0}}}}, "", "did you mean \"payload_mass\"");
  check({{"noise_std", {{"distribution", "uniform"}, {"min", 0.0}, {"max", 1e-6}}}}, "", "leg sensors");
  check(ok, "--samples 0", "--samples");
  check(ok, "--delay 9", "--delay");
  // No uncertainty section at all.
  json none = short_scenario(ok);
  none.erase("uncertainty");
  write_file(dir_ / "none.json", none.dump(2));
  const auto r = run_sptune("verify " + (dir_ / "none.json").string() + " --out " + (dir_ / "never").string());
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("no \"uncertainty\" section"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sptune::test

namespace sptune::test {
namespace {

TEST(VerifyConsole, StatisticsCarryTheirUnitAndCountAndNoPercentileOfTooFewSamples) {
  const auto dir = make_temp_dir("verify-console");
  json s = short_scenario({{"payload_mass", {{"distribution", "uniform"}, {"min", 0.0}, {"max", 250.0}}}},
                          {{"limits", {{{"metric", "max_error"}, {"max", 0.005}}}}, {"sensitivity_step", 0.1}});
  write_file(dir / "s.json", s.dump(2));
  auto line_of = [](const std::string& out, const std::string& head) {  // the table row that starts with head
    const auto at = out.find("\n" + head + " ");
    return at == std::string::npos ? std::string() : out.substr(at + 1, out.find('\n', at + 1) - at - 1);
  };
  for (int n : {5, 25}) {
    const auto r = run_sptune("verify " + (dir / "s.json").string() + " -n " + std::to_string(n) +
                              " --threads 2 --out " + (dir / std::to_string(n)).string());
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_NE(r.out.find("metric (finished samples)          unit            n"), std::string::npos) << r.out;
    std::istringstream cells(line_of(r.out, "worst rms_error[x,y,z]"));
    std::vector<std::string> c;
    for (std::string w; cells >> w;) c.push_back(w);
    ASSERT_EQ(c.size(), 10u) << r.out;  // "worst" "rms_error[x,y,z]" unit n nominal mean P50 P95 P99 max
    EXPECT_EQ(c[2], "m");
    EXPECT_EQ(c[3], std::to_string(n));  // every sample of this controller finishes
    EXPECT_EQ(c[7] == "-", n < 20) << "P95 of " << n << " samples: " << c[7];
    EXPECT_EQ(c[8], "-") << "P99 of " << n << " samples";
    EXPECT_NE(line_of(r.out, "worst chattering").find(" N/s "), std::string::npos) << r.out;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sptune::test
